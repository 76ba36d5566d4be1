#include "sim/sensors/depth_camera_sim.hpp"

#include <boost/random/normal_distribution.hpp>
#include <cmath>

#include "sim/sensors/noise_stream.hpp"

namespace bipednav::sim {

Result<DepthCameraSim> DepthCameraSim::Create(const std::string& name, const DepthCameraConfig& c,
                                              const Eigen::Isometry3d& sensor_to_base, std::uint64_t seed) {
  const std::string key = "sensors." + name;
  if (c.width < 2 || c.width > 4096 || c.height < 2 || c.height > 4096) {
    return MakeError(key + ": width and height must be in [2, 4096]");
  }
  if (!(c.hfov_deg > 1.0 && c.hfov_deg < 170.0 && c.vfov_deg > 1.0 && c.vfov_deg < 170.0)) {
    return MakeError(key + ": hfov_deg and vfov_deg must be in (1, 170)");
  }
  if (!(c.rate_hz > 0.0 && c.rate_hz <= 120.0)) return MakeError(key + ".rate_hz must be in (0, 120]");
  if (!(c.min_range > 0.0 && c.max_range > c.min_range && std::isfinite(c.max_range))) {
    return MakeError(key + ": ranges must satisfy 0 < min_range < max_range");
  }
  if (!(c.depth_noise_coeff >= 0.0 && c.depth_noise_coeff < 1.0)) {
    return MakeError(key + ".depth_noise_coeff must be in [0, 1)");
  }
  return DepthCameraSim(name, c, sensor_to_base, seed);
}

DepthCameraSim::DepthCameraSim(const std::string& name, const DepthCameraConfig& c,
                               const Eigen::Isometry3d& sensor_to_base, std::uint64_t seed)
    : name_(name), config_(c), sensor_to_base_(sensor_to_base), seed_(seed) {
  fx_ = 0.5 * c.width / std::tan(0.5 * c.hfov_deg * M_PI / 180.0);
  fy_ = 0.5 * c.height / std::tan(0.5 * c.vfov_deg * M_PI / 180.0);
  pixel_dirs_.reserve(static_cast<std::size_t>(c.width) * c.height);
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      pixel_dirs_.push_back(Eigen::Vector3d(1.0, -(u + 0.5 - 0.5 * c.width) / fx_, -(v + 0.5 - 0.5 * c.height) / fy_).normalized());
    }
  }
}

Eigen::Vector3d DepthCameraSim::PixelDirection(int u, int v) const {
  return pixel_dirs_[static_cast<std::size_t>(v) * config_.width + u];
}

bool DepthCameraSim::Due(double now) const { return now + 1e-9 >= next_frame_ / config_.rate_hz; }

DepthCloud DepthCameraSim::Capture(double now, const Eigen::Isometry3d& sensor_in_world, RayCaster& caster) {
  while (Due(now)) ++next_frame_;
  const int w = config_.width, h = config_.height;
  const std::size_t n = pixel_dirs_.size();
  // A ray reaching max depth at the image corner is longer than max_range along its direction.
  caster.CastFan(sensor_in_world, pixel_dirs_, config_.max_range / pixel_dirs_.back().x() + 1e-6, ranges_);
  // Noise per row from its own stream (noise_stream.hpp), so rows run in parallel deterministically.
  points_.resize(n);
  keep_.resize(n);
  const std::uint64_t frame = static_cast<std::uint64_t>(next_frame_);
  caster.pool().Run(h, [&](int v0, int v1) {
    for (int v = v0; v < v1; ++v) {
      SplitMix64 rng(StreamSeed(seed_, frame, static_cast<std::uint64_t>(v)));
      boost::random::normal_distribution<double> unit(0.0, 1.0);
      for (std::size_t i = static_cast<std::size_t>(v) * w; i < static_cast<std::size_t>(v + 1) * w; ++i) {
        keep_[i] = 0;
        if (ranges_[i] == kNoHit) continue;
        const Eigen::Vector3d& d = pixel_dirs_[i];
        double depth = ranges_[i] * d.x();
        if (config_.depth_noise_coeff > 0.0) depth += config_.depth_noise_coeff * depth * depth * unit(rng);
        if (depth < config_.min_range || depth > config_.max_range) continue;
        points_[i] = (d * (depth / d.x())).cast<float>();
        keep_[i] = 1;
      }
    }
  }, /*min_size=*/8);  // a row is width draws and divisions: worth sharing from a few rows on
  DepthCloud cloud;
  cloud.sensor_name = name_;
  cloud.stamp = now;
  cloud.sensor_to_base = sensor_to_base_;
  cloud.width = w;
  cloud.height = h;
  cloud.points.reserve(n);
  cloud.pixels.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep_[i]) continue;
    cloud.points.push_back(points_[i]);
    cloud.pixels.push_back(static_cast<std::int32_t>(i));
  }
  return cloud;
}

}  // namespace bipednav::sim
