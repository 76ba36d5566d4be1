// The navigator's current belief of the robot base pose in the odometry frame: dead reckoning of
// the measured body-frame velocity (the walking controller's report) between fixes, so a depth
// frame taken between two LiDAR sweeps is placed with the pose of its own time, corrected at each
// fix from the localisation source (LOAM at 10 Hz, or ground truth) as a complementary filter:
//   planar pose += gain * (fix - predicted)      (x, y, yaw; gain 1 takes the fix as it is)
// while height, roll and pitch are taken from the fix. A gain below 1 smooths the few-centimetre
// sweep-to-sweep jitter of scan matching, which a planner would otherwise chase near the goal,
// and keeps LOAM's long-term accuracy (the correction converges geometrically).
// Frames: odometry frame (REP-103), metres, radians.
#pragma once

#include <Eigen/Geometry>

#include "nav/common/planar_projection.hpp"
#include "nav/common/pose2d.hpp"

namespace bipednav::nav {

class PoseTracker {
 public:
  explicit PoseTracker(const Eigen::Isometry3d& initial_base_in_odom, double stamp = 0.0, double gain = 1.0)
      : gain_(gain), pose_(initial_base_in_odom), stamp_(stamp) {}

  /// A new localisation fix for the base at `stamp` (blended with the filter gain).
  void SetFix(const Eigen::Isometry3d& base_in_odom, double stamp);
  /// Advances the dead-reckoned pose to `now` with the measured body velocity.
  void Predict(double now, const Twist2D& body_velocity);

  const Eigen::Isometry3d& base_in_odom() const { return pose_; }
  Pose2D pose2d() const;
  double stamp() const { return stamp_; }

 private:
  double gain_;
  Eigen::Isometry3d pose_;
  double stamp_;
};


}  // namespace bipednav::nav
