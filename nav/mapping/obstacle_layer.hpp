// Obstacle layer (costmap_2d's ObstacleLayer, 2-D): marks the cells under projected obstacle
// points and clears, by Bresenham ray-tracing on the x-y plane, the cells between the sensor
// origin and every observed point, so a moving obstacle leaves no ghosts once the space it left
// is seen free again.
//
// Per update (UpdateBounds), over all observations buffered since the previous update:
//   1. clearing: for each free point (ground) the ray origin → point is cleared including the
//      point's cell; for each obstacle point the ray is cleared up to, excluding, its cell; rays
//      longer than raytrace_max_range (2-D) are cut there and cleared including the cut cell;
//   2. marking: each obstacle point within obstacle_max_range (2-D) of its origin marks its cell.
// Marking runs after all clearing, so marking wins over clearing in the same update. Rays that
// share an end cell (same observation) are traced once. Cells outside the grid are skipped.
// Limitation (as any 2-D ray-tracer): a low obstacle under a ray to a farther point is cleared.
//
// Per-cell state (layout of the master grid): cost::kNoInformation (never observed),
// cost::kFree, cost::kLethal. UpdateCosts writes kLethal → 254, kFree → 0 and never-observed →
// unknown_cost (paper: unexplored counts as free, so the default is cost::kFree).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "nav/common/result.hpp"
#include "nav/mapping/costmap_layer.hpp"
#include "nav/mapping/observation.hpp"

namespace bipednav::mapping {

struct ObstacleLayerConfig {
  double obstacle_max_range = 3.0;            // m, 2-D origin → point; farther points do not mark
  double raytrace_max_range = 3.5;            // m, 2-D; clearing rays are cut at this length
  std::uint8_t unknown_cost = cost::kFree;    // cost of never-observed cells (paper: free)
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const ObstacleLayerConfig& config);

class ObstacleLayer : public CostmapLayer {
 public:
  /// Validates obstacle_max_range > 0 and raytrace_max_range > 0.
  static Result<std::unique_ptr<ObstacleLayer>> Create(const ObstacleLayerConfig& config);

  /// Buffers an observation (odometry frame) for the next update.
  void AddObservation(const Observation& observation);
  void AddObservation(Observation&& observation);

  void MatchGeometry(const GridGeometry& geometry) override;
  void UpdateBounds(const Pose2D& robot, WorldBounds* bounds) override;
  void UpdateCosts(CostGrid* master, const CellWindow& window) override;

  const GridGeometry& geometry() const { return geometry_; }
  const std::vector<std::uint8_t>& states() const { return state_; }
  std::size_t pending_observations() const { return pending_.size(); }

 private:
  explicit ObstacleLayer(const ObstacleLayerConfig& config) : config_(config) {}
  void Set(const Cell& c, std::uint8_t state);
  void Touch(Cell a, Cell b);  // grow touched_ by the box of two cells (clamped to the grid)
  void Process(const Observation& obs);

  ObstacleLayerConfig config_;
  GridGeometry geometry_;
  std::vector<std::uint8_t> state_;
  std::vector<std::uint32_t> stamp_;  // per-cell ray de-duplication tag
  std::uint32_t epoch_ = 0;
  std::vector<Observation> pending_;
  CellWindow touched_;  // holds every cell whose state changed since the last UpdateBounds
};

}  // namespace bipednav::mapping
