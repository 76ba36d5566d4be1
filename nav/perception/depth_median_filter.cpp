#include "nav/perception/depth_median_filter.hpp"

#include <algorithm>
#include <array>

namespace bipednav::perception {

namespace {

// Median of 9 by the classic 19 compare-exchange network (Paeth / Devillard's opt_med9):
// branch-free min/max, about 5x faster than nth_element on 9 floats.
inline void Sort2(float& a, float& b) {
  const float lo = std::min(a, b);
  b = std::max(a, b);
  a = lo;
}
float Median9(float* p) {
  Sort2(p[1], p[2]); Sort2(p[4], p[5]); Sort2(p[7], p[8]);
  Sort2(p[0], p[1]); Sort2(p[3], p[4]); Sort2(p[6], p[7]);
  Sort2(p[1], p[2]); Sort2(p[4], p[5]); Sort2(p[7], p[8]);
  Sort2(p[0], p[3]); Sort2(p[5], p[8]); Sort2(p[4], p[7]);
  Sort2(p[3], p[6]); Sort2(p[1], p[4]); Sort2(p[2], p[5]);
  Sort2(p[4], p[7]); Sort2(p[4], p[2]); Sort2(p[6], p[4]);
  Sort2(p[4], p[2]);
  return p[4];
}

}  // namespace

Result<void> Validate(const DepthMedianConfig& c) {
  if (c.window < 1 || c.window > 9 || c.window % 2 == 0) {
    return MakeError("DepthMedianConfig: window must be odd and in [1, 9] (got " + std::to_string(c.window) + ")");
  }
  if (!(c.min_range >= 0.0)) return MakeError("DepthMedianConfig: min_range must be >= 0");
  return {};
}

Result<DepthMedianFilter> DepthMedianFilter::Create(const DepthMedianConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return DepthMedianFilter(c);
}

const std::vector<Eigen::Vector3f>& DepthMedianFilter::Apply(const DepthCloud& cloud) {
  const std::size_t n = cloud.points.size();
  const int w = cloud.width;
  const int h = cloud.height;
  if (!enabled() || cloud.pixels.size() != n || w <= 0 || h <= 0) return cloud.points;
  const std::size_t pixel_count = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  range_image_.assign(pixel_count, 0.0f);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t px = cloud.pixels[k];
    if (px < 0 || static_cast<std::size_t>(px) >= pixel_count) return cloud.points;
    range_image_[static_cast<std::size_t>(px)] = cloud.points[k].norm();
  }
  const int half = config_.window / 2;
  const float min_range = static_cast<float>(config_.min_range);
  std::array<float, 81> votes{};
  filtered_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f& p = cloud.points[k];
    const float r = range_image_[static_cast<std::size_t>(cloud.pixels[k])];
    if (!(r >= min_range) || !(r > 0.0f)) {
      filtered_[k] = p;
      continue;
    }
    const int u = cloud.pixels[k] % w;
    const int v = cloud.pixels[k] / w;
    std::size_t count = 0;
    for (int dv = -half; dv <= half; ++dv) {
      const int vv = v + dv;
      if (vv < 0 || vv >= h) continue;
      for (int du = -half; du <= half; ++du) {
        const int uu = u + du;
        if (uu < 0 || uu >= w) continue;
        const float q = range_image_[static_cast<std::size_t>(vv) * static_cast<std::size_t>(w) + static_cast<std::size_t>(uu)];
        if (q > 0.0f) votes[count++] = q;
      }
    }
    float median;
    if (count == 9) {
      median = Median9(votes.data());
    } else {
      const std::size_t mid = (count - 1) / 2;  // count >= 1: the point itself votes
      std::nth_element(votes.begin(), votes.begin() + static_cast<std::ptrdiff_t>(mid),
                       votes.begin() + static_cast<std::ptrdiff_t>(count));
      median = votes[mid];
    }
    filtered_[k] = p * (median / r);
  }
  return filtered_;
}

}  // namespace bipednav::perception
