// Routes MuJoCo's global warning and error callbacks into a process-wide record, so that runs and
// tests can fail on any MuJoCo warning instead of it scrolling by on stderr. MuJoCo's own error
// handler would exit(); ours throws MujocoError, which callers turn into a clean failure.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace bipednav::sim {

struct MujocoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Installs the handlers (idempotent, thread-safe).
void InstallMujocoMessageHandlers();
/// Warnings recorded since the last call (and clears them).
std::vector<std::string> TakeMujocoWarnings();

}  // namespace bipednav::sim
