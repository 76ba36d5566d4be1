// Planar pose and velocity types shared by mapping, planning and the executive.
// Frame: the odometry/map frame (x forward, y left, z up, REP-103); angles in radians, CCW positive.
#pragma once

#include <cmath>

namespace bipednav {

/// Planar pose in a world-fixed frame: position in metres, yaw in radians.
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// Body-frame velocity: vx forward and vy left in m/s, wz yaw rate in rad/s.
struct Twist2D {
  double vx = 0.0;
  double vy = 0.0;
  double wz = 0.0;
};

/// Wraps an angle to (-pi, pi].
inline double NormalizeAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

/// Smallest signed difference a - b, in (-pi, pi].
inline double AngleDiff(double a, double b) { return NormalizeAngle(a - b); }

inline double Distance(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace bipednav
