#include "nav/odometry/voxel_filter.hpp"

#include <cmath>
#include <algorithm>
#include <utility>
#include <vector>

namespace bipednav::odometry {

std::int64_t VoxelKey(const Eigen::Vector3f& p, float leaf) {
  // 21 bits per axis (+-1e6 voxels), offset to be non-negative.
  constexpr std::int64_t kOffset = 1 << 20;
  constexpr std::int64_t kMask = (1 << 21) - 1;
  const auto ix = (static_cast<std::int64_t>(std::floor(p.x() / leaf)) + kOffset) & kMask;
  const auto iy = (static_cast<std::int64_t>(std::floor(p.y() / leaf)) + kOffset) & kMask;
  const auto iz = (static_cast<std::int64_t>(std::floor(p.z() / leaf)) + kOffset) & kMask;
  return (ix << 42) | (iy << 21) | iz;
}

FeatureCloud VoxelDownsample(const FeatureCloud& cloud, float leaf) {
  if (leaf <= 0.0f || cloud.empty()) return cloud;
  // Points grouped by voxel through one sort by (key, index) (no hash map: no allocation per
  // voxel); within a voxel they stay in index order, so its sum and its nearest-to-mean choice
  // (first index on ties) are what an in-order pass gives.
  std::vector<std::pair<std::int64_t, std::uint32_t>> order(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) order[i] = {VoxelKey(cloud[i].position, leaf), static_cast<std::uint32_t>(i)};
  std::sort(order.begin(), order.end());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> chosen;  // (first index of the voxel, chosen index)
  for (std::size_t b = 0; b < order.size();) {
    std::size_t e = b;
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (; e < order.size() && order[e].first == order[b].first; ++e) sum += cloud[order[e].second].position;
    const Eigen::Vector3f mean = sum / static_cast<float>(e - b);
    std::uint32_t best = order[b].second;
    float best_d = INFINITY;
    for (std::size_t j = b; j < e; ++j) {
      const float d = (cloud[order[j].second].position - mean).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = order[j].second;
      }
    }
    chosen.emplace_back(order[b].second, best);
    b = e;
  }
  std::sort(chosen.begin(), chosen.end());  // voxels in order of their first point
  FeatureCloud out;
  out.reserve(chosen.size());
  for (const auto& [first, best] : chosen) out.push_back(cloud[best]);
  return out;
}

}  // namespace bipednav::odometry
