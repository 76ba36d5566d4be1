// Per-stage timing statistics of a run (docs/metrics.md, `timing_ms`): every sample is one call of
// a pipeline stage, measured on a monotonic clock, in milliseconds.
#pragma once

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace bipednav::sim {

struct TimingSummary {
  double mean = 0.0, p50 = 0.0, p99 = 0.0, max = 0.0;  // ms
  long count = 0;
};

class TimingStats {
 public:
  void Add(const std::string& stage, double milliseconds) { samples_[stage].push_back(milliseconds); }
  /// Summary per stage; percentiles by the nearest-rank method.
  std::map<std::string, TimingSummary> Summaries() const;

 private:
  std::map<std::string, std::vector<double>> samples_;
};

/// Times a scope on std::chrono::steady_clock and adds it to a TimingStats stage.
class ScopedTimer {
 public:
  ScopedTimer(TimingStats& stats, std::string stage)
      : stats_(stats), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    stats_.Add(stage_, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count());
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  TimingStats& stats_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace bipednav::sim
