// FreeSpaceOracle (executive interface) on the tick's local costmap (PlanningInputs): backing off
// (or the final approach's straight line) is allowed when the robot's footprint circle swept
// along it is free by the one footprint rule of nav/common/swept_circle.hpp (no lethal and no
// never-observed cell under it, cells outside the map count as never observed), sampled every
// half cell. The circle is shrunk by one cell so that the lattice does not flag a footprint that
// only grazes an obstacle.
#pragma once

#include "nav/common/cost_grid.hpp"
#include "nav/executive/planner_interfaces.hpp"

namespace bipednav::nav {

class CostmapFreeSpace final : public FreeSpaceOracle {
 public:
  explicit CostmapFreeSpace(double footprint_radius) : footprint_radius_(footprint_radius) {}
  /// False without a local costmap in `world`. The robot's own place (the start) is not checked.
  bool IsFreeBehind(const Pose2D& pose, double distance, const PlanningInputs& world) override;
  /// False without a local costmap in `world`. Both ends are checked.
  bool IsSegmentFree(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const PlanningInputs& world) override;

 private:
  double footprint_radius_;
};

}  // namespace bipednav::nav
