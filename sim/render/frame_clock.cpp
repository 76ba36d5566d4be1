#include "sim/render/frame_clock.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace bipednav::sim::render {

Result<FrameClock> FrameClock::Create(double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) return MakeError("FrameClock: fps must be > 0");
  return FrameClock(fps);
}

int FrameClock::Take(double t) {
  if (!(t >= 0.0)) return 0;
  // Frames k with k / fps <= t (a tiny tolerance absorbs floating-point step sums).
  const long last = static_cast<long>(std::floor(t * fps_ + 1e-9));
  if (last < next_) return 0;
  const int due = static_cast<int>(last - next_ + 1);
  next_ = last + 1;
  return due;
}

Result<SnapshotSchedule> SnapshotSchedule::Create(std::vector<double> times_s) {
  for (double t : times_s) {
    if (!std::isfinite(t) || t < 0.0) {
      return MakeError("SnapshotSchedule: times must be finite and >= 0");
    }
  }
  std::sort(times_s.begin(), times_s.end());
  return SnapshotSchedule(std::move(times_s));
}

int SnapshotSchedule::Take(double t) {
  int due = 0;
  while (next_ < times_.size() && times_[next_] <= t + 1e-9) {
    ++next_;
    ++due;
  }
  return due;
}

}  // namespace bipednav::sim::render
