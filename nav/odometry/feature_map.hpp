// Bounded local feature map for LOAM's scan-to-map step (Zhang & Singh 2014, Sec. VI), in the
// LOAM origin frame (the initial LiDAR pose). Edge and planar points are kept one per voxel
// (the first point to reach a voxel stays), cropped to a box around the latest sensor position,
// and capped in count (oldest points leave first), so memory and search cost stay bounded.
// Carving: before a sweep is added, map points it saw through (range_image.hpp) are removed, so
// a pedestrian's or a moved box's old returns and a vanished wall do not stay in the map to pull
// later registrations; points near the ground are spared (grazing floor returns would look
// "seen through" between rings). Only points that have been in the map for min_age are matched;
// they are indexed for the neighbour searches on a grid (neighbour_grid.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_set>

#include "nav/common/parallel_for.hpp"
#include "nav/common/result.hpp"
#include "nav/odometry/correspondences.hpp"
#include "nav/odometry/range_image.hpp"

namespace bipednav::odometry {

struct FeatureMapConfig {
  double edge_voxel = 0.1;          // m
  double plane_voxel = 0.4;         // m
  double crop_half_size_xy = 15.0;  // m, half side of the square kept around the sensor
  double crop_half_size_z = 5.0;    // m
  std::size_t max_points = 40000;   // per cloud (edges, planes)
  // A point is matched against only once it is this old (s): a walking person's returns from
  // the last sweeps sit where the person still nearly is and would hold the estimate to them;
  // older ones are carved (seen through) or too far off to match.
  double min_age = 1.0;
  bool carve = true;                // remove map points the new sweep saw through
  double carve_max_range = 30.0;    // m from the sensor
  double carve_margin = 0.2;        // m beyond the point, plus carve_margin_ratio of its range
  double carve_margin_ratio = 0.03;
  double carve_min_height = 0.3;    // m above the ground: lower points are never carved
  int carve_azimuth_bins = 900;     // range-image columns (0.4 deg)
  double carve_elevation_tolerance = 0.005;  // rad between a point and a ring's elevation
  double neighbour_cell = 1.0;      // m, cells of the mature points' search grid (speed only)
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const FeatureMapConfig& config);

/// What a sweep saw, for carving: its range image, the pose of its sensor frame and the ground.
struct Carving {
  const RangeImage& image;
  Eigen::Isometry3d lidar_in_map;
  double ground_z;  // m, map frame; NaN: unknown (only points above the sensor are carved)
};

class FeatureMap {
 public:
  static Result<FeatureMap> Create(const FeatureMapConfig& config);

  /// Carves with `carving` (if given), adds points given in the map frame and observed at
  /// `stamp` (s), crops around `sensor_position` (map frame, m) and rebuilds the neighbour grids of
  /// the mature points. Returns the points carved. With a pool the carving tests run on its
  /// threads (each map point's test is independent: same result).
  std::size_t Insert(const FeatureCloud& edges, const FeatureCloud& planes, const Eigen::Vector3d& sensor_position,
                     double stamp, const Carving* carving = nullptr, ParallelFor* pool = nullptr);

  /// The mature points (at least min_age old), which registrations match against.
  const IndexedCloud& edges() const { return edges_.mature; }
  const IndexedCloud& planes() const { return planes_.mature; }
  /// Every kept point, mature or not.
  std::size_t size() const { return edges_.points.size() + planes_.points.size(); }
  bool empty() const { return edges_.mature.cloud.empty() && planes_.mature.cloud.empty(); }
  const FeatureMapConfig& config() const { return config_; }

 private:
  struct Layer {
    FeatureCloud points;
    std::vector<double> stamps;  // when each point entered the map, s
    std::vector<std::int64_t> keys;  // each point's voxel (VoxelKey); occupied holds exactly these
    std::unordered_set<std::int64_t> occupied;
    /// Keeps the points i with keep(i) (in order) and frees the others' voxels; returns how many left.
    template <typename Keep>
    std::size_t RemoveUnless(const Keep& keep);
    IndexedCloud mature;
  };
  explicit FeatureMap(const FeatureMapConfig& c) : config_(c) {}
  std::size_t Carve(const Carving& carving, Layer* layer, ParallelFor* pool) const;
  void Update(const FeatureCloud& add, float leaf, const Eigen::Vector3d& centre, double stamp, Layer* layer) const;

  FeatureMapConfig config_;
  Layer edges_;
  Layer planes_;
};

}  // namespace bipednav::odometry
