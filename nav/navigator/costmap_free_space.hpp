// FreeSpaceOracle (executive interface) on the tick's local costmap (PlanningInputs): backing off is allowed when the
// robot's footprint circle, swept straight back by the asked distance, covers no lethal cell and
// no never-observed cell (cost 255, when the map keeps unknown cells apart). The circle is shrunk
// by one cell so that the lattice does not flag a footprint that only grazes an obstacle.
#pragma once

#include "nav/common/cost_grid.hpp"
#include "nav/executive/planner_interfaces.hpp"

namespace bipednav::nav {

class CostmapFreeSpace final : public FreeSpaceOracle {
 public:
  explicit CostmapFreeSpace(double footprint_radius) : footprint_radius_(footprint_radius) {}
  /// False without a local costmap in `world`.
  bool IsFreeBehind(const Pose2D& pose, double distance, const PlanningInputs& world) override;

 private:
  double footprint_radius_;
};

}  // namespace bipednav::nav
