#include "nav/navigator/pose_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::nav {

void PoseTracker::SetFix(const Eigen::Isometry3d& base_in_odom, double stamp) {
  if (gain_ >= 1.0) {
    pose_ = base_in_odom;
    stamp_ = stamp;
    return;
  }
  const Pose2D predicted = ToPose2D(pose_);
  const Pose2D fix = ToPose2D(base_in_odom);
  const Pose2D blended{predicted.x + gain_ * (fix.x - predicted.x), predicted.y + gain_ * (fix.y - predicted.y),
                       NormalizeAngle(predicted.yaw + gain_ * AngleDiff(fix.yaw, predicted.yaw))};
  // Keep the fix's tilt and height; replace its heading and planar position by the blend.
  const Eigen::Matrix3d undo_yaw = Eigen::AngleAxisd(-fix.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose_.linear() = Eigen::AngleAxisd(blended.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * undo_yaw * base_in_odom.linear();
  pose_.translation() = Eigen::Vector3d(blended.x, blended.y, base_in_odom.translation().z());
  stamp_ = std::max(stamp_, stamp);
}

void PoseTracker::Predict(double now, const Twist2D& v) {
  const double dt = now - stamp_;
  if (!(dt > 0.0) || !std::isfinite(v.vx) || !std::isfinite(v.vy) || !std::isfinite(v.wz)) return;
  // Planar motion in the heading frame: rotate about world z, translate along the heading.
  const double yaw = ToPose2D(pose_).yaw;
  const double mid = yaw + 0.5 * v.wz * dt;
  const Eigen::Vector3d step(std::cos(mid) * v.vx * dt - std::sin(mid) * v.vy * dt,
                             std::sin(mid) * v.vx * dt + std::cos(mid) * v.vy * dt, 0.0);
  pose_.translation() += step;
  pose_.linear() = Eigen::AngleAxisd(v.wz * dt, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose_.linear();
  stamp_ = now;
}

Pose2D PoseTracker::pose2d() const { return ToPose2D(pose_); }

}  // namespace bipednav::nav
