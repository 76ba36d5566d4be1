// The one way a pipeline stage is timed: a StageTimer reads std::chrono::steady_clock (monotonic)
// when it is made and appends {stage, elapsed milliseconds} to a StageTimings list when it goes
// out of scope (RAII). The navigator hands its list down to the parts it drives (map building,
// the planners through PlanningInputs) and out with Navigator::TakeTimings(); the run's metrics
// summarise the samples per stage (docs/metrics.md, `timing_ms`). A null list means "not timed
// this call": the timer then records nothing, so a stage that did not run leaves no sample.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace bipednav {

struct StageTiming {
  std::string stage;  // pipeline stage name (the metrics' timing_ms keys)
  double ms = 0.0;    // wall-clock duration of one call, milliseconds
};

using StageTimings = std::vector<StageTiming>;

class StageTimer {
 public:
  /// Times the enclosing scope as `stage`, appended to `*timings` (nothing when null).
  StageTimer(StageTimings* timings, const char* stage)
      : timings_(timings), stage_(stage), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    if (timings_ == nullptr) return;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    timings_->push_back(StageTiming{stage_, ms});
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  StageTimings* timings_;
  const char* stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace bipednav
