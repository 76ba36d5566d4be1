#include "nav/odometry/local_map.hpp"

#include <cmath>

#include "nav/odometry/voxel_filter.hpp"

namespace bipednav::odometry {

Result<LocalMap> LocalMap::Create(const LocalMapConfig& c) {
  if (!(c.edge_voxel > 0.0) || !(c.plane_voxel > 0.0))
    return MakeError("LocalMapConfig: voxel sizes must be > 0");
  if (!(c.crop_half_size_xy > 0.0) || !(c.crop_half_size_z > 0.0))
    return MakeError("LocalMapConfig: crop sizes must be > 0");
  if (c.max_points < 100) return MakeError("LocalMapConfig: max_points must be >= 100");
  return LocalMap(c);
}

void LocalMap::Update(const FeatureCloud& add, float leaf, const Eigen::Vector3d& centre, IndexedCloud* cloud,
                      std::unordered_set<std::int64_t>* occupied) const {
  for (const FeaturePoint& p : add) {
    if (occupied->insert(VoxelKey(p.position, leaf)).second) cloud->cloud.push_back(p);
  }
  const Eigen::Vector3f c = centre.cast<float>();
  const float hxy = static_cast<float>(config_.crop_half_size_xy);
  const float hz = static_cast<float>(config_.crop_half_size_z);
  const std::size_t excess =
      cloud->cloud.size() > config_.max_points ? cloud->cloud.size() - config_.max_points : 0;
  FeatureCloud kept;
  kept.reserve(cloud->cloud.size() - excess);
  bool removed = excess > 0;
  for (std::size_t i = excess; i < cloud->cloud.size(); ++i) {
    const Eigen::Vector3f d = cloud->cloud[i].position - c;
    if (std::fabs(d.x()) <= hxy && std::fabs(d.y()) <= hxy && std::fabs(d.z()) <= hz) {
      kept.push_back(cloud->cloud[i]);
    } else {
      removed = true;
    }
  }
  if (removed) {
    occupied->clear();
    for (const FeaturePoint& p : kept) occupied->insert(VoxelKey(p.position, leaf));
  }
  cloud->cloud = std::move(kept);
  cloud->Build();
}

void LocalMap::Insert(const FeatureCloud& edges, const FeatureCloud& planes, const Eigen::Vector3d& sensor_position) {
  Update(edges, static_cast<float>(config_.edge_voxel), sensor_position, &edges_, &edge_voxels_);
  Update(planes, static_cast<float>(config_.plane_voxel), sensor_position, &planes_, &plane_voxels_);
}

}  // namespace bipednav::odometry
