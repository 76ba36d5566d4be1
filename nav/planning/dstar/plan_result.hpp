// What one global-planner call returns: a status (nav/common/plan_status.hpp), the path as cells and world waypoints, its cost
// and work statistics. Frame: the map (odometry) frame of the CostGrid, metres.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "nav/common/grid_geometry.hpp"
#include "nav/common/plan_status.hpp"
#include "nav/planning/dstar/traversal_cost.hpp"

namespace bipednav::planning {

struct PlanStats {
  std::size_t expansions = 0;        // D* Lite vertex expansions (queue pops) in this call
  std::size_t total_expansions = 0;  // since the planner was created
  std::size_t vertex_updates = 0;    // vertex updates caused by map changes since the last call
  std::size_t queue_size = 0;        // size of the priority queue after this call
  bool search_restarted = false;     // a fresh search began (new goal, SetMap, snapped goal moved,
                                     // a geometry change that could not be re-anchored)
  bool geometry_changed = false;     // the map's geometry changed since the last call; with
                                     // !search_restarted the search state was re-anchored
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoMap;
  std::vector<Cell> cells;                 // start -> goal, consecutive 8-neighbours (kOk only)
  std::vector<Eigen::Vector2d> waypoints;  // world-frame centres of `cells`, metres
  double cost = kInfCost;                  // sum of edge costs along `cells` (traversal_cost.hpp)
  double length = 0.0;                     // geometric length of `cells`, metres
  Cell start_cell;                         // the cell the search used as start (after snapping)
  Cell goal_cell;                          // the cell the search used as goal (after snapping)
  bool start_snapped = false;              // the start position's cell was untraversable
  bool goal_snapped = false;               // the goal position's cell was untraversable
  PlanStats stats;

  bool ok() const { return status == PlanStatus::kOk; }
};

}  // namespace bipednav::planning
