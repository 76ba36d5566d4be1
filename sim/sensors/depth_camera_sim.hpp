// Simulated depth camera (Intel RealSense D430 by default), ray-cast in the world.
//
// Pinhole model: image width x height pixels, horizontal/vertical fields of view hfov/vfov,
// focal lengths fx = (w/2)/tan(hfov/2), fy = (h/2)/tan(vfov/2), principal point at the centre.
// Pixel (u, v) (u right, v down, centres at +0.5) looks along, in the sensor frame (x optical
// axis, y left, z up): d = (1, -(u + 0.5 - w/2)/fx, -(v + 0.5 - h/2)/fy).
// Depth is measured along x; valid in [min_range, max_range]. Noise: Gaussian with stddev
// depth_noise_coeff * depth^2 (stereo depth error grows with the square of the distance; the
// D430's ~50 mm baseline and 0.08 px subpixel accuracy give ~0.0036 / m); each image row of each
// frame draws its noise from its own stream (noise_stream.hpp; Boost's ziggurat normal), so the
// rows are processed on the ray caster's threads and the same seed gives the same image.
// Frames fire at rate_hz on sim time (first frame at t = 0), all pixels from one pose.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "nav/common/sensor_data.hpp"
#include "sim/sensors/ray_caster.hpp"

namespace bipednav::sim {

struct DepthCameraConfig {
  bool enabled = true;
  int width = 106;              // px (848 / 8: the fast navigation default)
  int height = 60;              // px (480 / 8)
  double hfov_deg = 87.0;
  double vfov_deg = 58.0;
  double rate_hz = 10.0;        // frames per second (the local map's rate)
  double min_range = 0.2;       // m
  double max_range = 10.0;      // m
  double depth_noise_coeff = 0.0036;  // 1/m: stddev = coeff * depth^2
};

class DepthCameraSim {
 public:
  static Result<DepthCameraSim> Create(const std::string& name, const DepthCameraConfig& config,
                                       const Eigen::Isometry3d& sensor_to_base, std::uint64_t seed);

  /// True when a frame is due at or before `now`.
  bool Due(double now) const;
  /// Captures a frame from the sensor's world pose and advances the schedule.
  DepthCloud Capture(double now, const Eigen::Isometry3d& sensor_in_world, RayCaster& caster);

  /// Unit ray direction of pixel (u, v) in the sensor frame.
  Eigen::Vector3d PixelDirection(int u, int v) const;
  const DepthCameraConfig& config() const { return config_; }
  const std::string& name() const { return name_; }

 private:
  DepthCameraSim(const std::string& name, const DepthCameraConfig& c, const Eigen::Isometry3d& sensor_to_base,
                 std::uint64_t seed);

  std::string name_;
  DepthCameraConfig config_;
  Eigen::Isometry3d sensor_to_base_;
  double fx_ = 1.0, fy_ = 1.0;
  std::vector<Eigen::Vector3d> pixel_dirs_;  // unit, sensor frame, row-major
  std::uint64_t seed_;
  long next_frame_ = 0;
  std::vector<double> ranges_;     // per pixel, row-major (scratch)
  std::vector<Eigen::Vector3f> points_;
  std::vector<char> keep_;
};

}  // namespace bipednav::sim
