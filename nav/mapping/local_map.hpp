// The paper's local map (Sec. II-C): 0.05 m cells, a rolling window centred on the robot, an
// obstacle layer (marking + ray-traced clearing) followed by an inflation layer whose non-zero
// costs penalise but do not forbid passage (see inflation_layer.hpp for the cost formula).
//
// Rolling: at each Update() the window is re-centred on the robot on the world-fixed lattice
// (origin = (round(robot / resolution) − cells / 2) · resolution), so cells keep their world
// squares; cells that enter the window start as never observed (cost `obstacle.unknown_cost`,
// free by default). A move reports MapChange.geometry_changed (see layered_costmap.hpp).
// The update rate is the caller's: the navigator's `local_map_frequency` (paper: 10 Hz).
// Frame: odometry.
#pragma once

#include <memory>

#include "nav/common/result.hpp"
#include "nav/mapping/inflation_layer.hpp"
#include "nav/mapping/layered_costmap.hpp"
#include "nav/mapping/obstacle_layer.hpp"

namespace bipednav::mapping {

struct LocalMapConfig {
  double resolution = 0.05;        // m per cell (paper)
  double width = 6.0;              // m along x; holds the 2.9 m camera crop ahead and behind
  double height = 6.0;             // m along y
  ObstacleLayerConfig obstacle;
  InflationLayerConfig inflation;
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const LocalMapConfig& config);

class LocalMap {
 public:
  static Result<LocalMap> Create(const LocalMapConfig& config);

  /// Buffers an observation (odometry frame) for the next Update().
  void AddObservation(const Observation& observation);

  /// Re-centres the window on the robot, applies the buffered observations, inflates.
  MapChange Update(const Pose2D& robot);

  const CostGrid& grid() const { return costmap_->grid(); }
  const GridGeometry& geometry() const { return costmap_->grid().geometry; }
  const ObstacleLayer& obstacle_layer() const { return *obstacle_; }
  const LocalMapConfig& config() const { return config_; }

  /// The window geometry centred on (x, y) (the lattice rule above).
  GridGeometry WindowAt(double x, double y) const;

 private:
  LocalMap(const LocalMapConfig& config, std::unique_ptr<LayeredCostmap> costmap, ObstacleLayer* obstacle)
      : config_(config), costmap_(std::move(costmap)), obstacle_(obstacle) {}

  LocalMapConfig config_;
  std::unique_ptr<LayeredCostmap> costmap_;
  ObstacleLayer* obstacle_;  // owned by costmap_
};

}  // namespace bipednav::mapping
