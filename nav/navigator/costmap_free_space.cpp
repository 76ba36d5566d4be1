#include "nav/navigator/costmap_free_space.hpp"

#include <algorithm>
#include <cmath>

#include "nav/common/swept_circle.hpp"

namespace bipednav::nav {
namespace {

bool SweepFree(const CostGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double footprint_radius,
               bool include_start) {
  const double resolution = grid.geometry.resolution;
  return SweptCircleFree(grid, a, b, std::max(0.0, footprint_radius - resolution), 0.5 * resolution, include_start);
}

}  // namespace

bool CostmapFreeSpace::IsFreeBehind(const Pose2D& pose, double distance, const PlanningInputs& world) {
  if (!world.local_costmap || !(distance >= 0.0)) return false;
  const Eigen::Vector2d from(pose.x, pose.y);
  const Eigen::Vector2d to = from - distance * Eigen::Vector2d(std::cos(pose.yaw), std::sin(pose.yaw));
  return SweepFree(*world.local_costmap, from, to, footprint_radius_, /*include_start=*/false);
}

bool CostmapFreeSpace::IsSegmentFree(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                     const PlanningInputs& world) {
  if (!world.local_costmap) return false;
  return SweepFree(*world.local_costmap, from, to, footprint_radius_, /*include_start=*/true);
}

}  // namespace bipednav::nav
