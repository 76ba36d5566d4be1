// Post-processing of a D* Lite cell path into waypoints for the local planner (TEB):
//  1. line-of-sight pruning: from each kept waypoint, jump to the farthest later path cell whose
//     straight segment (supercover, supercover_line.hpp) touches no blocked cell; a cell is
//     blocked when it is off the map or its cost >= lethal_threshold (kNoInformation = 255 is
//     free when unknown_is_free). Lowering lethal_threshold (e.g. to 128) keeps shortcuts out of
//     the inflation zone; where the path itself has to pass such cells, it is kept cell by cell.
//  2. optional resampling so consecutive waypoints are at most max_waypoint_spacing apart.
// The first and last waypoints are always the centres of the first and last path cells.
// Frame: the CostGrid's world frame, metres.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "nav/common/cost_grid.hpp"
#include "nav/common/cost_values.hpp"
#include "nav/common/result.hpp"

namespace bipednav::planning {

struct PathSmootherConfig {
  /// Shortcut segments may not touch cells with cost >= this. Default 253: inscribed and lethal.
  std::uint8_t lethal_threshold = cost::kInscribed;
  /// Treat kNoInformation (255) as free, as the planner does by default.
  bool unknown_is_free = true;
  /// Metres; 0 disables resampling.
  double max_waypoint_spacing = 0.0;
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const PathSmootherConfig& config);

class PathSmoother {
 public:
  static Result<PathSmoother> Create(const PathSmootherConfig& config);

  /// Waypoints for `cells` (start -> goal) on `map`. Empty input gives empty output.
  std::vector<Eigen::Vector2d> Smooth(const CostGrid& map, const std::vector<Cell>& cells) const;

  /// Whether the segment between the centres of a and b touches no blocked cell.
  bool SegmentClear(const CostGrid& map, Cell a, Cell b) const;

  const PathSmootherConfig& config() const { return config_; }

 private:
  explicit PathSmoother(const PathSmootherConfig& config) : config_(config) {}
  bool Blocked(const CostGrid& map, Cell c) const;

  PathSmootherConfig config_;
};

}  // namespace bipednav::planning
