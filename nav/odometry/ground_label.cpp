#include "nav/odometry/ground_label.hpp"

#include "nav/odometry/fast_atan2.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::odometry {

std::vector<std::vector<char>> LabelGround(const std::vector<std::vector<const LidarPoint*>>& by_ring,
                                           const Eigen::Vector3f& up, const GroundLabelConfig& config,
                                           ParallelFor* pool) {
  std::vector<std::vector<char>> ground(by_ring.size());
  for (std::size_t r = 0; r < by_ring.size(); ++r) ground[r].assign(by_ring[r].size(), 0);
  if (!config.enabled || by_ring.size() < 2 || !(config.azimuth_bin > 0.0)) return ground;
  const int bins = std::max(1, static_cast<int>(std::ceil(2.0 * M_PI / config.azimuth_bin)));
  const float scale = static_cast<float>(bins / (2.0 * M_PI));
  // Azimuth bin of every return, computed once (FastAtan2: error < 1e-4 rad << one bin).
  std::vector<std::vector<int>> bin(by_ring.size());
  const auto bin_rings = [&](int begin, int end) {
    for (std::size_t r = static_cast<std::size_t>(begin); r < static_cast<std::size_t>(end); ++r) {
      bin[r].resize(by_ring[r].size());
      for (std::size_t k = 0; k < by_ring[r].size(); ++k) {
        const Eigen::Vector3f& p = by_ring[r][k]->position;
        const float a = FastAtan2(p.y(), p.x()) + static_cast<float>(M_PI);  // [0, 2 pi]
        bin[r][k] = std::min(bins - 1, std::max(0, static_cast<int>(a * scale)));
      }
    }
  };
  const int rings = static_cast<int>(by_ring.size());
  if (pool != nullptr) {
    pool->Run(rings, bin_rings, /*min_size=*/2);
  } else {
    bin_rings(0, rings);
  }
  const float sin_slope = static_cast<float>(std::sin(config.max_slope));
  std::vector<int> upper(static_cast<std::size_t>(bins));
  for (std::size_t r = 0; r + 1 < by_ring.size(); ++r) {
    const auto& lo = by_ring[r];
    const auto& hi = by_ring[r + 1];
    std::fill(upper.begin(), upper.end(), -1);
    bool any_below = false;
    for (std::size_t k = 0; k < hi.size(); ++k) {
      if (hi[k]->position.dot(up) >= 0.0f) continue;
      upper[static_cast<std::size_t>(bin[r + 1][k])] = static_cast<int>(k);
      any_below = true;
    }
    if (!any_below) break;  // rings above: none reaches below the sensor
    for (std::size_t k = 0; k < lo.size(); ++k) {
      const Eigen::Vector3f& p = lo[k]->position;
      if (p.dot(up) >= 0.0f) continue;
      const int j = upper[static_cast<std::size_t>(bin[r][k])];
      if (j < 0) continue;
      const Eigen::Vector3f d = hi[static_cast<std::size_t>(j)]->position - p;
      const float n = d.norm();
      if (n > 0.0f && std::fabs(d.dot(up)) <= sin_slope * n) {
        ground[r][k] = 1;
        ground[r + 1][static_cast<std::size_t>(j)] = 1;
      }
    }
  }
  return ground;
}

}  // namespace bipednav::odometry
