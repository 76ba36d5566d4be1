// Deterministic voxel-grid downsampling of feature clouds: one output point per occupied cubic
// voxel (the input point closest to the voxel's centroid, so ring and time stay meaningful).
// Output order: order of the first point of each voxel in the input (stable, seed-free).
#pragma once

#include <cstdint>

#include "nav/odometry/feature_set.hpp"

namespace bipednav::odometry {

/// Integer key of the voxel containing p for a cubic leaf of `leaf` m (leaf > 0).
std::int64_t VoxelKey(const Eigen::Vector3f& p, float leaf);

/// Downsamples `cloud` with cubic voxels of edge `leaf` m. leaf <= 0 returns the input.
FeatureCloud VoxelNearestToCentroid(const FeatureCloud& cloud, float leaf);

}  // namespace bipednav::odometry
