// Bounded local feature map for LOAM's scan-to-map step (Zhang & Singh 2014, Sec. VI), in the
// LOAM origin frame (the initial LiDAR pose). Edge and planar points are kept one per voxel
// (the first point to reach a voxel stays), cropped to a box around the latest sensor position,
// and capped in count (oldest points leave first), so memory and KD-tree cost stay bounded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_set>

#include "nav/common/result.hpp"
#include "nav/odometry/correspondences.hpp"

namespace bipednav::odometry {

struct LocalMapConfig {
  double edge_voxel = 0.1;          // m
  double plane_voxel = 0.2;         // m
  double crop_half_size_xy = 15.0;  // m, half side of the square kept around the sensor
  double crop_half_size_z = 5.0;    // m
  std::size_t max_points = 40000;   // per cloud (edges, planes)
};

class LocalMap {
 public:
  static Result<LocalMap> Create(const LocalMapConfig& config);

  /// Adds points given in the origin frame, crops around `sensor_position` (origin frame, m)
  /// and rebuilds the KD-trees.
  void Insert(const FeatureCloud& edges, const FeatureCloud& planes, const Eigen::Vector3d& sensor_position);

  const IndexedCloud& edges() const { return edges_; }
  const IndexedCloud& planes() const { return planes_; }
  bool empty() const { return edges_.cloud.empty() && planes_.cloud.empty(); }
  const LocalMapConfig& config() const { return config_; }

 private:
  explicit LocalMap(const LocalMapConfig& c) : config_(c) {}
  void Update(const FeatureCloud& add, float leaf, const Eigen::Vector3d& centre, IndexedCloud* cloud,
              std::unordered_set<std::int64_t>* occupied) const;

  LocalMapConfig config_;
  IndexedCloud edges_;
  IndexedCloud planes_;
  std::unordered_set<std::int64_t> edge_voxels_;
  std::unordered_set<std::int64_t> plane_voxels_;
};

}  // namespace bipednav::odometry
