#include "nav/navigator/mover_mask.hpp"

#include <algorithm>
#include <cmath>

#include "nav/common/segment_distance.hpp"

namespace bipednav::nav {

Result<void> Validate(const MoverMaskConfig& c) {
  if (!(c.margin >= 0.0) || !(c.trail >= 0.0)) return MakeError("passing: mover mask margin and trail must be >= 0");
  return {};
}

void ClearMovers(CostGrid& grid, const std::vector<planning::Mover>& movers, const MoverMaskConfig& config) {
  const GridGeometry& g = grid.geometry;
  for (const planning::Mover& m : movers) {
    const Eigen::Vector2d head = m.position, tail = m.position - config.trail * m.velocity;
    const double r = m.radius + config.margin;
    const Eigen::Vector2d lo = head.cwiseMin(tail) - Eigen::Vector2d::Constant(r);
    const Eigen::Vector2d hi = head.cwiseMax(tail) + Eigen::Vector2d::Constant(r);
    const Cell c0 = g.WorldToCellUnchecked(lo.x(), lo.y());
    const Cell c1 = g.WorldToCellUnchecked(hi.x(), hi.y());
    for (int j = std::max(c0.j, 0); j <= std::min(c1.j, g.height - 1); ++j) {
      for (int i = std::max(c0.i, 0); i <= std::min(c1.i, g.width - 1); ++i) {
        std::uint8_t& cell = grid.At(Cell{i, j});
        if (!cost::IsLethal(cell)) continue;
        if (PointSegmentDistance(Eigen::Vector2d(g.CellCenterX(i), g.CellCenterY(j)), tail, head) <= r) cell = cost::kFree;
      }
    }
  }
}

}  // namespace bipednav::nav
