// Baseline for the D* Lite benchmarks: a plain A* from scratch (start -> goal) with exactly the
// planner's cost model (nav/planning/dstar/traversal_cost.hpp) and octile heuristic. Buffers are
// reused across calls with generation stamps, so a call costs only the cells it touches.
#pragma once

#include <cstdint>
#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/planning/dstar/traversal_cost.hpp"

namespace bipednav::bench {

struct AStarResult {
  bool found = false;
  double cost = planning::kInfCost;
  std::size_t expansions = 0;  // vertices closed
  std::vector<Cell> path;      // start -> goal
};

class AStar {
 public:
  explicit AStar(const planning::TraversalCostModel& model) : model_(model) {}
  AStarResult Plan(const CostGrid& map, Cell start, Cell goal);

 private:
  planning::TraversalCostModel model_;
  std::vector<double> g_;
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> seen_;    // generation in which g_/parent_ were written
  std::vector<std::uint32_t> closed_;  // generation in which the vertex was closed
  std::uint32_t generation_ = 0;
};

}  // namespace bipednav::bench
