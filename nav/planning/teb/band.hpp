// The timed elastic band b = [s_1, ΔT_1, s_2, ΔT_2, …, s_n] of Rösmann et al.
// (docs/architecture.md), stored exactly in that interleaved order in one vector:
//   b[4k + 0] = x_k, b[4k + 1] = y_k, b[4k + 2] = β_k   (pose k, world frame, m / rad)
//   b[4k + 3] = ΔT_k                                    (s, time from pose k to pose k+1)
// for k = 0 … n−1 (no ΔT after the last pose), so b.size() == 4n − 1. Segment k's variables
// (pose k, ΔT_k, pose k+1) are the contiguous block b[4k … 4k+6]. The first and last poses are
// fixed (robot pose and local goal); the optimiser moves the contiguous block b[3 … 4n−5].
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/common/pose2d.hpp"
#include "nav/planning/teb/teb_config.hpp"

namespace bipednav::planning {

struct TimedPose {
  Pose2D pose;
  double t = 0.0;  // s from the band start
};

struct Band {
  Eigen::VectorXd b;

  int NumPoses() const { return static_cast<int>((b.size() + 1) / 4); }
  int NumSegments() const { return NumPoses() - 1; }
  double X(int k) const { return b[4 * k]; }
  double Y(int k) const { return b[4 * k + 1]; }
  double Theta(int k) const { return b[4 * k + 2]; }
  double Dt(int k) const { return b[4 * k + 3]; }
  Eigen::Vector2d Position(int k) const { return {b[4 * k], b[4 * k + 1]}; }
  Pose2D PoseAt(int k) const { return {b[4 * k], b[4 * k + 1], b[4 * k + 2]}; }
  double TotalTime() const;
  /// Time at pose k: the sum of ΔT before it.
  double TimeAt(int k) const;
  std::vector<TimedPose> TimedPoses() const;

  /// Builds a band from n >= 2 poses and n − 1 intervals.
  static Band FromPoses(const std::vector<Pose2D>& poses, const std::vector<double>& dts);
};

/// Initialises a band along a polyline (world frame, first point = robot position, last point =
/// local goal): poses every ~max_vel_x·dt_ref metres, yaw along the path, the start yaw at the
/// start and goal_yaw at the end, and ΔT from the velocity limits (at least min_samples poses).
Band InitBandAlongPath(const std::vector<Eigen::Vector2d>& polyline, double start_yaw,
                       double goal_yaw, const TebConfig& config);

/// teb_local_planner's autoResize: split segments with ΔT > dt_ref + dt_hysteresis (while fewer
/// than max_samples poses) and merge those with ΔT < dt_ref − dt_hysteresis (while more than
/// min_samples). Returns whether the band changed.
bool AutoResize(Band& band, const TebConfig& config);

/// Warm start: moves the band's start to `start`, dropping the poses the robot already passed,
/// and its end to `goal`. Returns false (band untouched) when the goal moved farther than
/// force_reinit_new_goal_dist, i.e. the band should be re-initialised.
bool UpdateBandEnds(Band& band, const Pose2D& start, const Pose2D& goal, const TebConfig& config);

}  // namespace bipednav::planning
