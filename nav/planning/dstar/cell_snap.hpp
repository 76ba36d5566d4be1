// Snapping a start or goal cell that lies in an untraversable cell to the nearest traversable one.
#pragma once

#include <optional>

#include "nav/common/cost_grid.hpp"
#include "nav/planning/dstar/traversal_cost.hpp"

namespace bipednav::planning {

/// The traversable cell of `map` (per `model`) nearest to `c`, by Euclidean distance between cell
/// centres, within `max_distance` metres (inclusive); `c` itself when it is traversable. `c` may
/// lie outside the grid. Ties go to the first cell in ring order (deterministic). nullopt if none.
std::optional<Cell> NearestTraversableCell(const CostGrid& map, const TraversalCostModel& model, Cell c,
                                           double max_distance);

}  // namespace bipednav::planning
