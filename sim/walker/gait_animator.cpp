#include "sim/walker/gait_animator.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::sim {

Result<GaitAnimator> GaitAnimator::Create(const GaitConfig& c) {
  if (!(c.step_frequency_standing > 0.0)) return MakeError("gait.step_frequency_standing must be > 0");
  if (!(c.step_frequency_per_speed >= 0.0)) return MakeError("gait.step_frequency_per_speed must be >= 0");
  for (double a : {c.sway_amplitude, c.bob_amplitude, c.roll_amplitude}) {
    if (!(a >= 0.0) || !std::isfinite(a)) return MakeError("gait amplitudes must be finite and >= 0");
  }
  return GaitAnimator(c);
}

double GaitAnimator::Cadence(const Twist2D& v) const {
  return config_.step_frequency_standing + config_.step_frequency_per_speed * std::hypot(v.vx, v.vy);
}

void GaitAnimator::Advance(const Twist2D& velocity, double dt) {
  velocity_ = velocity;
  phase_ = std::fmod(phase_ + 2.0 * M_PI * Cadence(velocity) * dt, 2.0 * M_PI);
}

GaitOffset GaitAnimator::Offset() const {
  return GaitOffset{config_.sway_amplitude * std::sin(phase_), -config_.bob_amplitude * std::cos(2.0 * phase_),
                    config_.roll_amplitude * std::sin(phase_)};
}

std::vector<std::pair<std::string, double>> GaitAnimator::JointAngles() const {
  // Step length follows speed; the hip swings by atan(step / 2 / leg length), the swing leg's
  // knee and tarsus flex to lift the foot. Visual only: sensors never see the robot.
  constexpr double kLegLength = 0.9;
  const double stride = std::hypot(velocity_.vx, velocity_.vy) / Cadence(velocity_);
  const double hip_amp = std::atan2(0.5 * stride, kLegLength) * (velocity_.vx < 0.0 ? -1.0 : 1.0);
  const double s = std::sin(phase_);
  const double turn = std::clamp(velocity_.wz / Cadence(velocity_) * 0.5, -0.3, 0.3);
  std::vector<std::pair<std::string, double>> q;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;  // left leg leads when sin(phase) > 0
    const std::string p = side == 0 ? "left_" : "right_";
    const double swing = std::max(0.0, sign * s);
    q.emplace_back(p + "hip_pitch", -hip_amp * sign * std::cos(phase_));
    q.emplace_back(p + "knee", -0.35 * swing);
    q.emplace_back(p + "tarsus", 0.45 * swing);
    q.emplace_back(p + "hip_yaw", turn * swing);
    q.emplace_back(p + "hip_roll", -config_.roll_amplitude * s);
    q.emplace_back(p + "shoulder_pitch", 0.6 * hip_amp * sign * std::cos(phase_));
  }
  return q;
}

}  // namespace bipednav::sim
