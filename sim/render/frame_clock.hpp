// FrameClock: decides when video frames are due in SIM time, so a video at `fps` shows sim time
// at the true rate whatever the physics step (frame k is due at t = k / fps), and snapshot times
// for figures (--figure-times).
#pragma once

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "nav/common/result.hpp"

namespace bipednav::sim::render {

class FrameClock {
 public:
  /// fps > 0.
  static Result<FrameClock> Create(double fps);

  /// Number of frames due up to and including sim time `t` (s) that were not yet taken, and marks
  /// them taken. When the physics step is longer than 1/fps this is > 1: push the same image that
  /// many times to keep the video's clock equal to sim time. The first call at t >= 0 yields >= 1.
  int Take(double t);

  /// Sim time (s) of the next frame that will be due.
  double next_time() const { return static_cast<double>(next_) / fps_; }

 private:
  explicit FrameClock(double fps) : fps_(fps) {}
  double fps_;
  long next_ = 0;  // index of the next frame
};

/// Snapshot schedule for figures: Take(t) returns how many of the (sorted) requested times are
/// <= t and not yet taken (usually 0 or 1).
class SnapshotSchedule {
 public:
  /// Times must be finite and >= 0; they are sorted, duplicates kept.
  static Result<SnapshotSchedule> Create(std::vector<double> times_s);
  int Take(double t);
  bool done() const { return next_ >= times_.size(); }
  /// The next time not yet taken (s); +infinity when done.
  double next_time() const {
    return done() ? std::numeric_limits<double>::infinity() : times_[next_];
  }
  const std::vector<double>& times() const { return times_; }

 private:
  explicit SnapshotSchedule(std::vector<double> times) : times_(std::move(times)) {}
  std::vector<double> times_;
  std::size_t next_ = 0;
};

}  // namespace bipednav::sim::render
