#include "sim/walker/standin_walker.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::sim {
namespace {

double Track(double v, double target, double tau, double acc_lim, double dt) {
  const double rate = std::clamp((target - v) / tau, -acc_lim, acc_lim);
  const double next = v + rate * dt;
  // never overshoot the target within one sub-step
  return (target - v) * (target - next) < 0.0 ? target : next;
}

bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

Result<StandInWalker> StandInWalker::Create(const StandInWalkerConfig& c, const Pose2D& start, double start_time) {
  const double values[] = {c.max_vel_x, c.max_vel_x_backwards, c.max_vel_y, c.max_vel_theta, c.acc_lim_x,
                           c.acc_lim_y, c.acc_lim_theta, c.time_constant, c.base_height, c.max_substep};
  for (double v : values) {
    if (!PositiveFinite(v)) return MakeError("stand-in walker: every limit, the time constant, base height and sub-step must be finite and > 0");
  }
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(start.yaw)) {
    return MakeError("stand-in walker: start pose must be finite");
  }
  auto gait = GaitAnimator::Create(c.gait);
  if (!gait) return MakeError(gait.error());
  return StandInWalker(c, *gait, start, start_time);
}

void StandInWalker::SetVelocityCommand(const Twist2D& command, double /*now*/) {
  // A non-finite command is treated as a stop: the walker must never be driven by NaN.
  if (!std::isfinite(command.vx) || !std::isfinite(command.vy) || !std::isfinite(command.wz)) {
    command_ = Twist2D{};
    return;
  }
  command_.vx = std::clamp(command.vx, -config_.max_vel_x_backwards, config_.max_vel_x);
  command_.vy = std::clamp(command.vy, -config_.max_vel_y, config_.max_vel_y);
  command_.wz = std::clamp(command.wz, -config_.max_vel_theta, config_.max_vel_theta);
}

void StandInWalker::Integrate(double dt) {
  const double tau = config_.time_constant;
  velocity_.vx = Track(velocity_.vx, command_.vx, tau, config_.acc_lim_x, dt);
  velocity_.vy = Track(velocity_.vy, command_.vy, tau, config_.acc_lim_y, dt);
  velocity_.wz = Track(velocity_.wz, command_.wz, tau, config_.acc_lim_theta, dt);
  // Exact integration of a constant body twist over dt (arc of a circle).
  const double dyaw = velocity_.wz * dt;
  double fx = dt, fy = 0.0;  // body displacement per unit velocity
  if (std::abs(dyaw) > 1e-9) {
    fx = std::sin(dyaw) / velocity_.wz;
    fy = (1.0 - std::cos(dyaw)) / velocity_.wz;
  }
  const double dx_body = velocity_.vx * fx - velocity_.vy * fy;
  const double dy_body = velocity_.vx * fy + velocity_.vy * fx;
  const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
  pose_.x += c * dx_body - s * dy_body;
  pose_.y += s * dx_body + c * dy_body;
  pose_.yaw = NormalizeAngle(pose_.yaw + dyaw);
  gait_.Advance(velocity_, dt);
}

ControllerStatus StandInWalker::Update(double now) {
  if (!std::isfinite(now)) return ControllerStatus{false, "stand-in walker: non-finite time"};
  while (now - time_ > 1e-12) {
    const double dt = std::min(config_.max_substep, now - time_);
    Integrate(dt);
    time_ += dt;
  }
  return ControllerStatus{};
}

BaseState StandInWalker::State() const {
  const GaitOffset g = gait_.Offset();
  BaseState s;
  s.stamp = time_;
  s.velocity = velocity_;
  const Eigen::Matrix3d heading = Eigen::AngleAxisd(pose_.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.base_in_world.linear() = heading * Eigen::AngleAxisd(g.roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  s.base_in_world.translation() =
      Eigen::Vector3d(pose_.x, pose_.y, config_.base_height + g.vertical) + heading * Eigen::Vector3d(0.0, g.lateral, 0.0);
  return s;
}

}  // namespace bipednav::sim
