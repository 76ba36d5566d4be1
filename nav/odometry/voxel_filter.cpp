#include "nav/odometry/voxel_filter.hpp"

#include <cmath>
#include <unordered_map>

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
  struct Acc {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    int count = 0;
    std::size_t first = 0;
  };
  std::unordered_map<std::int64_t, std::size_t> slot;
  std::vector<Acc> acc;
  std::vector<std::size_t> member(cloud.size());
  slot.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto key = VoxelKey(cloud[i].position, leaf);
    auto it = slot.find(key);
    if (it == slot.end()) {
      it = slot.emplace(key, acc.size()).first;
      acc.push_back(Acc{Eigen::Vector3f::Zero(), 0, i});
    }
    acc[it->second].sum += cloud[i].position;
    acc[it->second].count += 1;
    member[i] = it->second;
  }
  std::vector<std::size_t> best(acc.size());
  std::vector<float> best_d(acc.size(), INFINITY);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Acc& a = acc[member[i]];
    const float d = (cloud[i].position - a.sum / static_cast<float>(a.count)).squaredNorm();
    if (d < best_d[member[i]]) {
      best_d[member[i]] = d;
      best[member[i]] = i;
    }
  }
  FeatureCloud out;
  out.reserve(acc.size());
  for (std::size_t v = 0; v < acc.size(); ++v) out.push_back(cloud[best[v]]);
  return out;
}

}  // namespace bipednav::odometry
