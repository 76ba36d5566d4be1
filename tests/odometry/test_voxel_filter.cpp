// Voxel downsampling against a brute-force reference written from its contract
// (voxel_filter.hpp): one point per occupied voxel, the input point nearest the voxel's centroid
// (the first such on ties), voxels in the order of their first input point. Clouds with
// scattered points, points packed into few voxels, exact duplicates, and more points than the
// lookup table's first size; leaf <= 0 returns the input.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "nav/odometry/voxel_filter.hpp"

namespace bipednav::odometry {
namespace {

FeatureCloud Reference(const FeatureCloud& cloud, float leaf) {
  std::map<std::int64_t, std::vector<std::size_t>> members;
  std::vector<std::int64_t> first_order;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const std::int64_t key = VoxelKey(cloud[i].position, leaf);
    if (members[key].empty()) first_order.push_back(key);
    members[key].push_back(i);
  }
  FeatureCloud out;
  for (const std::int64_t key : first_order) {
    const std::vector<std::size_t>& m = members[key];
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (const std::size_t i : m) sum += cloud[i].position;
    const Eigen::Vector3f mean = sum / static_cast<float>(m.size());
    std::size_t best = m.front();
    for (const std::size_t i : m) {
      if ((cloud[i].position - mean).squaredNorm() < (cloud[best].position - mean).squaredNorm()) best = i;
    }
    out.push_back(cloud[best]);
  }
  return out;
}

void ExpectSame(const FeatureCloud& a, const FeatureCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position) << i;
    EXPECT_EQ(a[i].ring, b[i].ring) << i;
    EXPECT_EQ(a[i].time_in_sweep, b[i].time_in_sweep) << i;
  }
}

TEST(VoxelFilter, MatchesBruteForceReference) {
  std::mt19937 rng(5);
  for (const float extent : {0.3f, 3.0f, 40.0f}) {
    for (const std::size_t n : {1u, 7u, 200u, 5000u}) {
      std::uniform_real_distribution<float> u(-extent, extent);
      FeatureCloud cloud;
      for (std::size_t i = 0; i < n; ++i) {
        cloud.push_back(FeaturePoint{Eigen::Vector3f(u(rng), u(rng), u(rng)), static_cast<std::uint16_t>(i % 16),
                                     static_cast<float>(i)});
        if (i % 5 == 0) {  // an exact duplicate position, told apart by its ring: ties take the first
          cloud.push_back(cloud.back());
          cloud.back().ring = 99;
        }
      }
      for (const float leaf : {0.1f, 0.4f, 2.0f}) ExpectSame(VoxelNearestToCentroid(cloud, leaf), Reference(cloud, leaf));
    }
  }
}

TEST(VoxelFilter, NonPositiveLeafKeepsTheInput) {
  const FeatureCloud cloud = {FeaturePoint{Eigen::Vector3f(1.0f, 2.0f, 3.0f), 0, 0.0f},
                              FeaturePoint{Eigen::Vector3f(1.0f, 2.0f, 3.0f), 1, 0.5f}};
  ExpectSame(VoxelNearestToCentroid(cloud, 0.0f), cloud);
  ExpectSame(VoxelNearestToCentroid(cloud, -1.0f), cloud);
  EXPECT_TRUE(VoxelNearestToCentroid(FeatureCloud{}, 0.2f).empty());
}

}  // namespace
}  // namespace bipednav::odometry
