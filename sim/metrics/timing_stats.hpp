// Per-stage timing statistics of a run (docs/metrics.md, `timing_ms`): every sample is one call of
// a pipeline stage, measured on a monotonic clock, in milliseconds.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "nav/common/stage_timer.hpp"

namespace bipednav::sim {

struct TimingSummary {
  double mean = 0.0, p50 = 0.0, p99 = 0.0, max = 0.0;  // ms
  long count = 0;
};

class TimingStats {
 public:
  void Add(const std::string& stage, double milliseconds) { samples_[stage].push_back(milliseconds); }
  /// Every sample of a StageTimer list (nav/common/stage_timer.hpp).
  void Add(const StageTimings& timings) {
    for (const StageTiming& t : timings) Add(t.stage, t.ms);
  }
  /// Summary per stage; percentiles by the nearest-rank method.
  std::map<std::string, TimingSummary> Summaries() const;

 private:
  std::map<std::string, std::vector<double>> samples_;
};

}  // namespace bipednav::sim
