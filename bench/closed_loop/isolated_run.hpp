// Runs one measurement in a forked child process, so that each configuration of the benchmark
// starts from a fresh process (no warm caches, thread pools or allocations carried over) and its
// peak memory is its own: the child's maximum resident set size and CPU time come from wait4().
// The child's result is the text `work` returns, passed back through a pipe.
#pragma once

#include <functional>
#include <string>

#include "nav/common/result.hpp"

namespace bipednav::bench {

struct IsolatedResult {
  std::string output;       // what the child's work returned
  double peak_rss_mb = 0.0; // maximum resident set size of the child
  double cpu_s = 0.0;       // user + system CPU time of the child (all its threads)
};

/// Forks, runs `work` in the child and waits for it. Fails when the child fails (its exception
/// message, or how it died).
Result<IsolatedResult> RunIsolated(const std::function<std::string()>& work);

}  // namespace bipednav::bench
