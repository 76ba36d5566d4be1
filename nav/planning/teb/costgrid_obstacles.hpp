// Obstacle points for the TEB planner from a local CostGrid (costmap_2d values): cells with cost
// >= lethal_threshold (default kLethal; kNoInformation is never an obstacle) within max_radius of
// the robot become points, decimated by bucketing into grid-aligned squares of decimation_size (rounded to whole cells) (one point per
// bucket at the centroid of its cells, with the radius of the circle around the centroid that
// covers the member cells) and bounded to the max_points nearest the robot. Deterministic order: by
// distance to the robot, then by bucket index. World frame, metres.
#pragma once

#include <cstdint>

#include "nav/common/cost_grid.hpp"
#include "nav/common/cost_values.hpp"
#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"
#include "nav/planning/teb/obstacle.hpp"

namespace bipednav::planning {

struct CostGridObstacleConfig {
  double max_radius = 2.0;        // m around the robot (half of the 4 m local map)
  double decimation_size = 0.1;   // m bucket edge; <= grid resolution keeps every cell
  int max_points = 150;           // nearest buckets kept
  std::uint8_t lethal_threshold = cost::kLethal;  // 254: lethal cells only (not inscribed)
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const CostGridObstacleConfig& config);

class CostGridObstacleExtractor {
 public:
  static Result<CostGridObstacleExtractor> Create(const CostGridObstacleConfig& config);

  ObstacleList Extract(const CostGrid& grid, const Pose2D& robot) const;

 private:
  explicit CostGridObstacleExtractor(const CostGridObstacleConfig& c) : config_(c) {}
  CostGridObstacleConfig config_;
};

}  // namespace bipednav::planning
