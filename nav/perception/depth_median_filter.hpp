// Spatial median filter on a depth image's ranges (the job of the RealSense SDK's spatial
// post-processing filter, done here on the cloud so it works for any depth source).
//
// Stereo depth noise grows with the square of the range (the simulated D430: σ = 0.0036 z²,
// 2.8 cm at the paper's 2.9 m crop). Projected to the 0.1 m global map, that noise scatters a
// surface seen from 2.5-2.9 m over three cells instead of one. A median over each pixel's
// window x window neighbourhood cuts the noise of independent pixels by about 2.4 (3x3) while
// keeping depth edges (the output is always one of the window's own ranges, so it creates no
// "flying pixels" between a foreground object and the background).
//
// Rule per point with a known pixel (DepthCloud::pixels) and range >= min_range: the range
// becomes the median of the valid ranges in the window around its pixel (pixels without a
// return do not vote; the lower median for an even count), the direction is kept. Nearer
// points, where the noise is far below a map cell, are passed unchanged, as are all points of
// a cloud without pixel indices. Frame: the sensor frame in, the sensor frame out; metres.
#pragma once

#include <vector>

#include "nav/common/result.hpp"
#include "nav/common/sensor_data.hpp"
#include "nav/perception/point_types.hpp"

namespace bipednav::perception {

struct DepthMedianConfig {
  int window = 3;           // odd pixel size of the neighbourhood; 1 disables the filter
  double min_range = 1.0;   // m; nearer points are not filtered (σ < 4 mm there)
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const DepthMedianConfig& config);

class DepthMedianFilter {
 public:
  /// Validates: window odd and in [1, 9], min_range >= 0.
  static Result<DepthMedianFilter> Create(const DepthMedianConfig& config);

  bool enabled() const { return config_.window > 1; }

  /// The filtered points of `cloud` (sensor frame), aligned with cloud.points.
  /// Returns cloud.points unchanged when disabled or when the cloud has no usable pixel indices
  /// (pixels.size() != points.size(), or an index outside width x height).
  const std::vector<Eigen::Vector3f>& Apply(const DepthCloud& cloud);

  const DepthMedianConfig& config() const { return config_; }

 private:
  explicit DepthMedianFilter(const DepthMedianConfig& config) : config_(config) {}

  DepthMedianConfig config_;
  std::vector<float> range_image_;         // scratch, width x height, 0 = no return
  std::vector<Eigen::Vector3f> filtered_;  // scratch output
};

}  // namespace bipednav::perception
