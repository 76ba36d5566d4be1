#include "nav/planning/passing/stop_in_time.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nav/common/planar_motion.hpp"

namespace bipednav::planning {

Result<void> Validate(const StopInTimeConfig& c) {
  if (!(c.robot_radius >= 0.0)) return MakeError("stop_in_time: robot_radius must be >= 0");
  if (!(c.min_gap >= 0.0)) return MakeError("stop_in_time: min_gap must be >= 0");
  if (!(c.reaction_time >= 0.0)) return MakeError("stop_in_time: reaction_time must be >= 0");
  if (!(c.brake_decel > 0.0)) return MakeError("stop_in_time: brake_decel must be > 0");
  if (!(c.head_on_angle >= 0.0 && c.head_on_angle < M_PI / 2)) return MakeError("stop_in_time: head_on_angle must be in [0, pi/2)");
  return {};
}

Result<StopInTime> StopInTime::Create(const StopInTimeConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return StopInTime(c);
}

double StopInTime::AllowedClosingSpeed(double gap, double w) const {
  const double a = config_.brake_decel, tau = config_.reaction_time;
  w = std::max(0.0, w);
  const double room = gap - config_.min_gap - w * tau;
  if (!(room > 0.0)) return 0.0;
  const double b = tau + w / a;
  return a * (-b + std::sqrt(b * b + 2.0 * room / a));
}

StopInTimeResult StopInTime::Limit(const Pose2D& pose, const Twist2D& measured, const Twist2D& command,
                                   const std::vector<Mover>& movers) const {
  StopInTimeResult r;
  r.command = command;
  const Eigen::Vector2d u = HeadingToWorld(pose.yaw, command.vx, command.vy);
  const Eigen::Vector2d u_now = HeadingToWorld(pose.yaw, measured.vx, measured.vy);
  const Eigen::Vector2d p(pose.x, pose.y);
  for (const Mover& m : movers) {
    const Eigen::Vector2d d = m.position - p;
    const double dist = d.norm();
    if (dist < 1e-9) continue;
    const Eigen::Vector2d n = d / dist;
    const double c = u.dot(n);
    if (c <= 0.0) continue;
    const double gap = dist - config_.robot_radius - m.radius;
    // Does the mover's track reach a robot standing at p? (closest approach of o + v t, t >= 0)
    const double miss = ClosestApproach(m, p, std::numeric_limits<double>::infinity()).distance;
    const double vv = m.velocity.squaredNorm();
    // Only a mover coming against the robot's direction of motion counts its approach: stopping
    // then shortens the meeting; one crossing the robot's way is escaped by walking on, and a
    // robot braking for it would stand in its lane.
    const double speed = std::sqrt(vv), cmd_speed = u.norm();
    const bool against = speed > 0.0 && cmd_speed > 0.0 &&
                         m.velocity.dot(u) <= -std::cos(config_.head_on_angle) * speed * cmd_speed;
    const bool walks_into = against && miss < config_.robot_radius + m.radius + config_.min_gap;
    const double allowed = AllowedClosingSpeed(gap, walks_into ? -m.velocity.dot(n) : 0.0);
    const double now = u_now.dot(n);
    if (allowed >= c && allowed >= now) continue;
    const double scale = now > allowed ? 0.0 : allowed / c;
    if (scale < r.scale) {
      r.scale = scale;
      r.limiting_mover = m.id;
    }
  }
  r.command.vx *= r.scale;
  r.command.vy *= r.scale;
  return r;
}

}  // namespace bipednav::planning
