// What a sweep shows while it runs. On a terminal: one line redrawn in place,
//   [##########..........] 12/60 runs  2 failed  3 running  elapsed 1:23  ETA 4:10
// with the ETA from the mean wall time per finished run so far (elapsed / finished x remaining).
// Elsewhere (a log file, a Slurm output file): one line per finished run, no control characters.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace bipednav::sweep {

class ProgressDisplay {
 public:
  /// `total`: runs to do in this process; `live`: draw the in-place bar (a terminal).
  ProgressDisplay(std::ostream& out, int total, bool live);

  /// A run ended: `line` says which and how (printed as a line; the bar is redrawn after it).
  void Finished(bool failed, const std::string& line);
  /// Redraws the bar (live mode only) with the number of runs running now.
  void Tick(int running);
  /// Clears the bar (live mode).
  void Close();

  /// "1:23", "1:02:03" for a duration in seconds.
  static std::string Clock(double seconds);

 private:
  void Draw();

  std::ostream& out_;
  int total_;
  bool live_;
  int done_ = 0, failed_ = 0, running_ = 0;
  std::chrono::steady_clock::time_point start_;
  bool drawn_ = false;
};

}  // namespace bipednav::sweep
