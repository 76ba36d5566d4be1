// Runs child processes, at most `jobs` at a time, each with its stdout and stderr in a log file
// and stdin from /dev/null (posix_spawn, so a crash fails that child only). The parent polls at
// 10 Hz: it reaps finished children (reporting them in the order they end), starts the next,
// kills a child that outlives its time limit (SIGTERM, SIGKILL 5 s later) and calls on_tick for
// progress displays. SIGINT or SIGTERM to the parent stops the pool: nothing new starts, running
// children get SIGTERM (SIGKILL after 5 s) and children ended by that signal are not reported.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace bipednav::sweep {

struct ChildSpec {
  std::vector<std::string> argv;  // argv[0] is what the child sees as its name
  std::string log_path;           // stdout and stderr (truncated)
  double time_limit_s = 0.0;      // wall seconds; <= 0: none
};

struct ChildResult {
  std::size_t index = 0;     // into the specs
  int exit_code = -1;        // the child's exit status; 128 + signal when a signal ended it
  int signal = 0;            // the signal that ended it, 0 when it exited
  bool timed_out = false;    // killed for exceeding time_limit_s
  double wall_time_s = 0.0;
  std::string spawn_error;   // non-empty: the child never started (why)
};

struct PoolOptions {
  std::string program;  // the executable to spawn (e.g. /proc/self/exe)
  int jobs = 1;         // children at once, >= 1
};

/// Runs every spec; on_done for each child that ended (or failed to start); on_tick about ten
/// times a second with the number of children running. Returns false when a signal stopped it.
bool RunPool(const PoolOptions& options, const std::vector<ChildSpec>& specs,
             const std::function<void(const ChildResult&)>& on_done, const std::function<void(int running)>& on_tick);

/// "SIGKILL" for 9 etc.
std::string SignalName(int signal);

}  // namespace bipednav::sweep
