// SIGINT and SIGTERM as a request to stop a run: while a StopOnSignals lives, the first of them
// sets stop_flag() (the run loop ends the run as failed, the robot is stopped, video and metrics
// are finished) instead of killing the program; a second signal of the same kind kills it as
// usual. One instance at a time (signal handlers are process-wide).
#pragma once

#include <atomic>
#include <string>

namespace bipednav::cli {

class StopOnSignals {
 public:
  StopOnSignals();   // installs the handlers
  ~StopOnSignals();  // restores the previous ones
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  /// Becomes true on the first SIGINT or SIGTERM.
  const std::atomic<bool>* stop_flag() const;
  /// "SIGINT", "SIGTERM", or "" before any signal.
  std::string SignalName() const;
};

}  // namespace bipednav::cli
