// RateGate: runs a stage at a fixed frequency on sim time, phase-locked (the next due time
// advances by exactly one period, so the average rate is exact even when the tick period does
// not divide it); if more than a whole period was missed it re-locks to now. Force() makes the
// next Due() true and restarts the phase from that call.
#pragma once

namespace bipednav::nav {

class RateGate {
 public:
  explicit RateGate(double frequency_hz = 1.0) : period_(1.0 / frequency_hz) {}

  /// Returns true (and schedules the next run) when the stage should run at sim time `now` (s).
  bool Due(double now);
  /// The next Due() call returns true regardless of time.
  void Force() { forced_ = true; }
  double period() const { return period_; }

 private:
  static constexpr double kEpsilon = 1e-9;  // s, absorbs floating-point drift of sim time
  double period_;
  double next_ = 0.0;
  bool started_ = false;
  bool forced_ = false;
};

}  // namespace bipednav::nav
