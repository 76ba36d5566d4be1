// Runs a program to completion with its stdout and stderr captured together (posix_spawnp: the
// program is looked up on PATH unless it holds a '/'), e.g. sbatch or the report's plot script.
#pragma once

#include <string>
#include <vector>

#include "nav/common/result.hpp"

namespace bipednav::os {

struct Captured {
  int exit_code = 0;   // 128 + signal when a signal ended it
  std::string output;  // stdout and stderr, interleaved
};

/// Runs argv[0] with argv; an error only when it cannot be started (names the program and why).
Result<Captured> RunAndCapture(const std::vector<std::string>& argv);

}  // namespace bipednav::os
