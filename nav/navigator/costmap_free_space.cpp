#include "nav/navigator/costmap_free_space.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::nav {

bool CostmapFreeSpace::IsFreeBehind(const Pose2D& pose, double distance, const PlanningInputs& world) {
  const CostGrid* grid = world.local_costmap;
  if (!grid || !(distance >= 0.0)) return false;
  const GridGeometry& g = grid->geometry;
  const double step = 0.5 * g.resolution;
  const int samples = static_cast<int>(std::ceil(distance / step));
  const double radius = std::max(0.0, footprint_radius_ - g.resolution);
  const int r = static_cast<int>(std::ceil(radius / g.resolution));
  for (int k = 1; k <= samples; ++k) {
    const double s = std::min(distance, k * step);
    const double cx = pose.x - s * std::cos(pose.yaw), cy = pose.y - s * std::sin(pose.yaw);
    const Cell c0 = g.WorldToCellUnchecked(cx, cy);
    for (int dj = -r; dj <= r; ++dj) {
      for (int di = -r; di <= r; ++di) {
        const Cell c{c0.i + di, c0.j + dj};
        if (std::hypot(g.CellCenterX(c.i) - cx, g.CellCenterY(c.j) - cy) > radius) continue;
        if (!g.Contains(c)) return false;
        const std::uint8_t v = grid->At(c);
        if (v == cost::kNoInformation || v == cost::kLethal) return false;
      }
    }
  }
  return true;
}

}  // namespace bipednav::nav
