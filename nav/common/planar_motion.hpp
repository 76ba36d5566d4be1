// The planar motion model shared by the proprioceptive odometry sensor (which differentiates base
// poses into readings) and the navigator (which integrates readings back into poses), so that a
// noise-free reading dead-reckons the base exactly.
//   Reading over dt: heading-frame twist (vx, vy, wz), constant over the step.
//   Integration (midpoint heading): yaw1 = yaw0 + wz dt,
//     [x1; y1] = [x0; y0] + R(yaw0 + wz dt / 2) [vx; vy] dt.
//   Differentiation is its exact inverse for dt > 0.
// 6-DoF base pose from the planar pose and the IMU/leg-kinematics attitude and height:
//   R = Rz(yaw) Ry(pitch) Rx(roll), t = (x, y, height)   (Z-Y-X Euler angles, REP-103).
// Frames: world/odometry frame, metres, radians, seconds.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "nav/common/planar_projection.hpp"
#include "nav/common/pose2d.hpp"

namespace bipednav {

/// A heading-frame velocity (vx, vy) in the world frame, for heading yaw.
inline Eigen::Vector2d HeadingToWorld(double yaw, double vx, double vy) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Eigen::Vector2d(c * vx - s * vy, s * vx + c * vy);
}

/// The pose after moving with heading-frame twist v for dt seconds from p.
inline Pose2D IntegratePlanarTwist(const Pose2D& p, const Twist2D& v, double dt) {
  const double mid = p.yaw + 0.5 * v.wz * dt;
  const double c = std::cos(mid), s = std::sin(mid);
  return Pose2D{p.x + (c * v.vx - s * v.vy) * dt, p.y + (s * v.vx + c * v.vy) * dt, NormalizeAngle(p.yaw + v.wz * dt)};
}

/// The constant heading-frame twist that IntegratePlanarTwist turns from `from` into `to` in dt > 0.
inline Twist2D PlanarTwistBetween(const Pose2D& from, const Pose2D& to, double dt) {
  const double dyaw = AngleDiff(to.yaw, from.yaw);
  const double mid = from.yaw + 0.5 * dyaw;
  const double c = std::cos(mid), s = std::sin(mid);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return Twist2D{(c * dx + s * dy) / dt, (-s * dx + c * dy) / dt, dyaw / dt};
}

/// Roll and pitch of a base orientation about its heading frame (R = Rz(yaw) Ry(pitch) Rx(roll)).
inline void RollPitchOf(const Eigen::Matrix3d& R, double* roll, double* pitch) {
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d h = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  *pitch = std::asin(std::clamp(-h(2, 0), -1.0, 1.0));
  *roll = std::atan2(h(2, 1), h(2, 2));
}

/// The 6-DoF base pose from a planar pose, attitude (rad) and height (m).
inline Eigen::Isometry3d ComposeBasePose(const Pose2D& p, double roll, double pitch, double height) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.x, p.y, height);
  return t;
}

}  // namespace bipednav
