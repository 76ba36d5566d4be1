// The paper's global map (Sec. II-C): 0.1 m cells, two states — occupied (254) where any
// projected obstacle point falls, otherwise free (0); unexplored cells count as free. It is an
// obstacle layer (marking + ray-traced clearing, see obstacle_layer.hpp) in a LayeredCostmap,
// optionally followed by an inflation layer (off by default: the paper's map is 2-state).
//
// The map grows as the robot explores: before an update, if the robot or any buffered point
// (within raytrace range) lies closer than `grow_margin` to the edge, the grid is re-allocated on
// the same world lattice with `grow_margin` of room beyond it, keeping every world-fixed cell.
// The update rate is the caller's: the navigator's `global_map_frequency` (paper: 2 Hz,
// nav/navigator/navigator_config.hpp). Each Update() returns the MapChange for the D* Lite planner.
// Frame: odometry; the lattice is aligned to multiples of `resolution` from the frame origin.
#pragma once

#include <memory>

#include "nav/common/result.hpp"
#include "nav/mapping/inflation_layer.hpp"
#include "nav/mapping/layered_costmap.hpp"
#include "nav/mapping/obstacle_layer.hpp"

namespace bipednav::mapping {

struct GlobalMapConfig {
  double resolution = 0.1;       // m per cell (paper)
  double origin_x = -5.0;        // m, initial lower-left corner (rounded to the lattice)
  double origin_y = -5.0;        // m
  double width = 10.0;           // m, initial size along x (grows)
  double height = 10.0;          // m, initial size along y (grows)
  double grow_margin = 2.0;      // m of room kept beyond the robot and the points when growing
  double max_size = 500.0;       // m, the map never grows beyond this along x or y
  ObstacleLayerConfig obstacle;  // unknown_cost must stay free for the paper's 2-state map
  // An inflation layer (costs out to 0.6 m around occupied cells) so that D* Lite never routes
  // the robot through a gap narrower than its footprint (doorways, forests). The paper's global
  // map is two-state: inflate = false.
  bool inflate = true;
  InflationLayerConfig inflation{0.30, 0.6, 10.0};  // robot_radius, inflation_radius, cost_scaling_factor
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const GlobalMapConfig& config);

class GlobalMap {
 public:
  static Result<GlobalMap> Create(const GlobalMapConfig& config);

  /// Buffers an observation (odometry frame) for the next Update().
  void AddObservation(const Observation& observation);

  /// Grows the grid if needed, applies the buffered observations, reports the changed cells.
  MapChange Update(const Pose2D& robot);

  /// Makes the next Update() grow the map (if needed) to cover this point, e.g. a new goal.
  void EnsureCovers(double x, double y) { NeedRoom(x, y); }

  const CostGrid& grid() const { return costmap_->grid(); }
  const GridGeometry& geometry() const { return costmap_->grid().geometry; }
  const ObstacleLayer& obstacle_layer() const { return *obstacle_; }
  const GlobalMapConfig& config() const { return config_; }

 private:
  GlobalMap(const GlobalMapConfig& config, std::unique_ptr<LayeredCostmap> costmap, ObstacleLayer* obstacle)
      : config_(config), costmap_(std::move(costmap)), obstacle_(obstacle) {}
  void NeedRoom(double x, double y);

  GlobalMapConfig config_;
  std::unique_ptr<LayeredCostmap> costmap_;
  ObstacleLayer* obstacle_;  // owned by costmap_
  WorldBounds needed_;       // area the buffered points need
};

}  // namespace bipednav::mapping
