#include "nav/odometry/voxel_filter.hpp"

#include <cmath>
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

FeatureCloud VoxelNearestToCentroid(const FeatureCloud& cloud, float leaf) {
  if (leaf <= 0.0f || cloud.empty()) return cloud;
  // Voxels numbered in order of their first point through an open-addressing table (linear
  // probing, at most half full; no allocation per voxel); the table is only a lookup, so the
  // result does not depend on it: sums in index order, the point nearest the mean (first index
  // on ties), voxels in order of first appearance.
  std::size_t size = 64;
  while (size < 2 * cloud.size()) size *= 2;
  const int shift = 64 - __builtin_ctzll(size);
  struct Slot {
    std::int64_t key;
    std::uint32_t voxel;  // kEmpty: unused
  };
  constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  std::vector<Slot> table(size, Slot{0, kEmpty});
  std::vector<Eigen::Vector3f> sum;
  std::vector<std::uint32_t> count;
  std::vector<std::uint32_t> member(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const std::int64_t key = VoxelKey(cloud[i].position, leaf);
    std::size_t h = static_cast<std::size_t>((static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ull) >> shift);
    while (table[h].voxel != kEmpty && table[h].key != key) h = (h + 1) & (size - 1);
    if (table[h].voxel == kEmpty) {
      table[h] = Slot{key, static_cast<std::uint32_t>(sum.size())};
      sum.push_back(Eigen::Vector3f::Zero());
      count.push_back(0);
    }
    const std::uint32_t v = table[h].voxel;
    sum[v] += cloud[i].position;
    ++count[v];
    member[i] = v;
  }
  std::vector<std::uint32_t> best(sum.size());
  std::vector<float> best_d(sum.size(), INFINITY);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const std::uint32_t v = member[i];
    const float d = (cloud[i].position - sum[v] / static_cast<float>(count[v])).squaredNorm();
    if (d < best_d[v]) {
      best_d[v] = d;
      best[v] = static_cast<std::uint32_t>(i);
    }
  }
  FeatureCloud out;
  out.reserve(sum.size());
  for (const std::uint32_t i : best) out.push_back(cloud[i]);
  return out;
}

}  // namespace bipednav::odometry
