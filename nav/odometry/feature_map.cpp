#include "nav/odometry/feature_map.hpp"

#include <algorithm>
#include <cmath>

#include "nav/odometry/voxel_filter.hpp"

namespace bipednav::odometry {

Result<void> Validate(const FeatureMapConfig& c) {
  if (!(c.edge_voxel > 0.0) || !(c.plane_voxel > 0.0))
    return MakeError("FeatureMapConfig: voxel sizes must be > 0");
  if (!(c.crop_half_size_xy > 0.0) || !(c.crop_half_size_z > 0.0))
    return MakeError("FeatureMapConfig: crop sizes must be > 0");
  if (c.max_points < 100) return MakeError("FeatureMapConfig: max_points must be >= 100");
  if (!(c.min_age >= 0.0)) return MakeError("FeatureMapConfig: min_age must be >= 0");
  if (!(c.carve_max_range > 0.0) || !(c.carve_margin >= 0.0) || !(c.carve_margin_ratio >= 0.0) ||
      !(c.carve_min_height >= 0.0) || c.carve_azimuth_bins < 8 || !(c.carve_elevation_tolerance > 0.0))
    return MakeError("FeatureMapConfig: bad carving parameters");
  if (!(c.neighbour_cell > 0.0)) return MakeError("FeatureMapConfig: neighbour_cell must be > 0");
  return {};
}

Result<FeatureMap> FeatureMap::Create(const FeatureMapConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return FeatureMap(c);
}

template <typename Keep>
std::size_t FeatureMap::Layer::RemoveUnless(const Keep& keep) {
  // (Erasing the removed points' keys leaves the same set as rebuilding it from the kept ones:
  // a voxel holds at most one point.)
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!keep(i)) {
      occupied.erase(keys[i]);
      continue;
    }
    points[kept] = points[i];
    stamps[kept] = stamps[i];
    keys[kept] = keys[i];
    ++kept;
  }
  const std::size_t removed = points.size() - kept;
  points.resize(kept);
  stamps.resize(kept);
  keys.resize(kept);
  return removed;
}

std::size_t FeatureMap::Carve(const Carving& k, Layer* layer, ParallelFor* pool) const {
  const Eigen::Isometry3f to_lidar = k.lidar_in_map.inverse().cast<float>();
  const Eigen::Vector3f sensor = k.lidar_in_map.translation().cast<float>();
  const float min_z = std::isnan(k.ground_z) ? sensor.z() : static_cast<float>(k.ground_z + config_.carve_min_height);
  const float max_range2 = static_cast<float>(config_.carve_max_range * config_.carve_max_range);
  const int n = static_cast<int>(layer->points.size());
  std::vector<char> carve(static_cast<std::size_t>(n), 0);
  const auto test = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const Eigen::Vector3f& p = layer->points[static_cast<std::size_t>(i)].position;
      if (p.z() >= min_z && (p - sensor).squaredNorm() <= max_range2) {
        const Eigen::Vector3f q = to_lidar * p;
        carve[static_cast<std::size_t>(i)] =
            k.image.SeenThrough(q, static_cast<float>(config_.carve_margin + config_.carve_margin_ratio * q.norm())) ? 1 : 0;
      }
    }
  };
  if (pool) {
    pool->Run(n, test);
  } else {
    test(0, n);
  }
  // Carved voxels are free again for the new sweep's points.
  return layer->RemoveUnless([&](std::size_t i) { return !carve[i]; });
}

void FeatureMap::Update(const FeatureCloud& add, float leaf, const Eigen::Vector3d& centre, double stamp, Layer* layer) const {
  for (const FeaturePoint& p : add) {
    const std::int64_t key = VoxelKey(p.position, leaf);
    if (!layer->occupied.insert(key).second) continue;
    layer->points.push_back(p);
    layer->stamps.push_back(stamp);
    layer->keys.push_back(key);
  }
  // Crop to the box around the sensor and to max_points (oldest first).
  const Eigen::Vector3f c = centre.cast<float>();
  const float hxy = static_cast<float>(config_.crop_half_size_xy);
  const float hz = static_cast<float>(config_.crop_half_size_z);
  const std::size_t excess = layer->points.size() > config_.max_points ? layer->points.size() - config_.max_points : 0;
  layer->RemoveUnless([&](std::size_t i) {
    const Eigen::Vector3f d = layer->points[i].position - c;
    return i >= excess && std::fabs(d.x()) <= hxy && std::fabs(d.y()) <= hxy && std::fabs(d.z()) <= hz;
  });
  layer->mature.cloud.clear();
  for (std::size_t i = 0; i < layer->points.size(); ++i) {
    if (stamp - layer->stamps[i] >= config_.min_age - 1e-9) layer->mature.cloud.push_back(layer->points[i]);
  }
  layer->mature.Build(config_.neighbour_cell);
}

std::size_t FeatureMap::Insert(const FeatureCloud& edges, const FeatureCloud& planes, const Eigen::Vector3d& sensor_position,
                             double stamp, const Carving* carving, ParallelFor* pool) {
  const float edge_leaf = static_cast<float>(config_.edge_voxel), plane_leaf = static_cast<float>(config_.plane_voxel);
  std::size_t carved = 0;
  if (carving && config_.carve) carved = Carve(*carving, &edges_, pool) + Carve(*carving, &planes_, pool);
  Update(edges, edge_leaf, sensor_position, stamp, &edges_);
  Update(planes, plane_leaf, sensor_position, stamp, &planes_);
  return carved;
}

}  // namespace bipednav::odometry
