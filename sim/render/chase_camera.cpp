#include "sim/render/chase_camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

namespace bipednav::sim::render {
namespace {

constexpr double kGuardMargin = 0.05;  // m left in front of a hit by the last guard

double WrapDeg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0.0) a += 360.0;
  return a - 180.0;
}

// Unit vector from the eye towards the lookat point (MuJoCo's viewing direction).
Eigen::Vector3d ViewDirection(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg / kRadToDeg, el = elevation_deg / kRadToDeg;
  return Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

double Approach(double value, double target, double alpha, double max_step) {
  return value + std::clamp(alpha * (target - value), -max_step, max_step);
}

}  // namespace

Result<ChaseCamera> ChaseCamera::Create(const ChaseCameraConfig& c) {
  if (!(c.distance > 0.0)) return MakeError("ChaseCamera: distance must be > 0");
  if (!(c.elevation_deg > -90.0 && c.elevation_deg <= 0.0)) {
    return MakeError("ChaseCamera: elevation_deg must be in (-90, 0], got " + std::to_string(c.elevation_deg));
  }
  if (!(c.smoothing_time_s >= 0.0) || !(c.avoid_time_s >= 0.0)) {
    return MakeError("ChaseCamera: smoothing_time_s and avoid_time_s must be >= 0");
  }
  if (!std::isfinite(c.lookat_height) || !std::isfinite(c.azimuth_offset_deg)) {
    return MakeError("ChaseCamera: lookat_height and azimuth_offset_deg must be finite");
  }
  if (!(c.min_distance > 0.0 && c.min_distance <= c.distance) || !(c.clearance_m >= 0.0)) {
    return MakeError("ChaseCamera: need 0 < min_distance <= distance and clearance_m >= 0");
  }
  if (!(c.max_elevation_deg >= -89.0 && c.max_elevation_deg <= c.elevation_deg) || !(c.elevation_step_deg > 0.0)) {
    return MakeError("ChaseCamera: need -89 <= max_elevation_deg <= elevation_deg and elevation_step_deg > 0");
  }
  if (!(c.max_elevation_rate_deg_s > 0.0) || !(c.max_distance_rate_mps > 0.0)) {
    return MakeError("ChaseCamera: the rate limits must be > 0");
  }
  return ChaseCamera(c);
}

Eigen::Vector3d ChaseCamera::eye() const {
  return view_.lookat - view_.distance * ViewDirection(view_.azimuth_deg, view_.elevation_deg);
}

double ChaseCamera::FreeLength(const ClearDistance& clear, double elevation_deg) const {
  const Eigen::Vector3d back = -ViewDirection(view_.azimuth_deg, elevation_deg);  // lookat -> eye
  const double az = view_.azimuth_deg / kRadToDeg;
  const Eigen::Vector3d side(-std::sin(az), std::cos(az), 0.0);
  const Eigen::Vector3d up = back.cross(side).normalized();
  const double reach = config_.distance + config_.clearance_m;
  double free = clear(view_.lookat, back, reach);
  // Rays to four points around the eye: the boom is a tube of radius clearance_m.
  for (const Eigen::Vector3d& offset : {side, Eigen::Vector3d(-side), up, Eigen::Vector3d(-up)}) {
    const Eigen::Vector3d to = config_.distance * back + config_.clearance_m * offset;
    const double length = to.norm();
    const double hit = clear(view_.lookat, to / length, length);
    if (hit < length) free = std::min(free, hit * config_.distance / length);
  }
  return free >= reach ? config_.distance : std::max(0.0, free - config_.clearance_m);
}

ChaseCamera::Boom ChaseCamera::WantedBoom(const ClearDistance& clear) const {
  Boom best{config_.elevation_deg, -1.0};
  for (double el = config_.elevation_deg; el >= config_.max_elevation_deg - 1e-9; el -= config_.elevation_step_deg) {
    const double free = FreeLength(clear, el);
    if (free >= config_.distance) return {el, config_.distance};
    if (free > best.distance + 1e-6) best = {el, free};
  }
  best.distance = std::max(config_.min_distance, best.distance);
  return best;
}

CameraView ChaseCamera::Update(const Eigen::Vector3d& target_position, double heading_rad, double dt,
                               const ClearDistance& clear) {
  const Eigen::Vector3d lookat(target_position.x(), target_position.y(), config_.lookat_height);
  const double azimuth = WrapDeg(heading_rad * kRadToDeg + config_.azimuth_offset_deg);
  dt = std::max(0.0, dt);
  const bool snap = !initialised_;
  if (snap || config_.smoothing_time_s <= 0.0) {
    view_.lookat = lookat;
    view_.azimuth_deg = azimuth;
  } else {
    const double alpha = 1.0 - std::exp(-dt / config_.smoothing_time_s);
    view_.lookat += alpha * (lookat - view_.lookat);
    view_.azimuth_deg = WrapDeg(view_.azimuth_deg + alpha * WrapDeg(azimuth - view_.azimuth_deg));
  }
  if (snap) {
    view_.distance = config_.distance;
    view_.elevation_deg = config_.elevation_deg;
  }
  initialised_ = true;
  if (!clear) {
    view_.distance = config_.distance;
    view_.elevation_deg = config_.elevation_deg;
    return view_;
  }
  const Boom want = WantedBoom(clear);
  if (snap) {
    view_.elevation_deg = want.elevation_deg;
    view_.distance = want.distance;
  } else {
    const double alpha = config_.avoid_time_s <= 0.0 ? 1.0 : 1.0 - std::exp(-dt / config_.avoid_time_s);
    view_.elevation_deg = Approach(view_.elevation_deg, want.elevation_deg, alpha, config_.max_elevation_rate_deg_s * dt);
    view_.distance = Approach(view_.distance, want.distance, alpha, config_.max_distance_rate_mps * dt);
  }
  // Last guard: nothing may stand on the straight line from the robot to the eye.
  const Eigen::Vector3d back = -ViewDirection(view_.azimuth_deg, view_.elevation_deg);
  const double hit = clear(view_.lookat, back, view_.distance);
  if (hit < view_.distance) {
    view_.distance = std::max(0.1, hit - kGuardMargin);
    ++blocked_frames_;
  }
  return view_;
}

}  // namespace bipednav::sim::render
