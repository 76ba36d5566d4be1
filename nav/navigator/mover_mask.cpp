#include "nav/navigator/mover_mask.hpp"

#include <algorithm>
#include <cmath>

#include "nav/common/segment_distance.hpp"

namespace bipednav::nav {

Result<void> Validate(const MoverMaskConfig& c) {
  if (!(c.margin >= 0.0) || !(c.trail >= 0.0)) return MakeError("passing: mover mask margin and trail must be >= 0");
  return {};
}

namespace {

// Clears the lethal and inscribed cells of the box [lo, hi] whose centre and cost `inside` accepts.
template <typename Inside>
void ClearCells(CostGrid& grid, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Inside& inside) {
  const GridGeometry& g = grid.geometry;
  const Cell c0 = g.WorldToCellUnchecked(lo.x(), lo.y());
  const Cell c1 = g.WorldToCellUnchecked(hi.x(), hi.y());
  for (int j = std::max(c0.j, 0); j <= std::min(c1.j, g.height - 1); ++j) {
    for (int i = std::max(c0.i, 0); i <= std::min(c1.i, g.width - 1); ++i) {
      std::uint8_t& cell = grid.At(Cell{i, j});
      if (cost::IsLethal(cell) && inside(Eigen::Vector2d(g.CellCenterX(i), g.CellCenterY(j)), cell)) cell = cost::kFree;
    }
  }
}

}  // namespace

void ClearMovers(CostGrid& grid, const std::vector<planning::Mover>& movers, const MoverMaskConfig& config) {
  for (const planning::Mover& m : movers) {
    const Eigen::Vector2d head = m.position, tail = m.position - config.trail * m.velocity;
    const double r = m.radius + config.margin;
    ClearCells(grid, head.cwiseMin(tail) - Eigen::Vector2d::Constant(r), head.cwiseMax(tail) + Eigen::Vector2d::Constant(r),
               [&](const Eigen::Vector2d& p, std::uint8_t) { return PointSegmentDistance(p, tail, head) <= r; });
  }
}

void ClearTrack(CostGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius, double footprint,
                const MoverMaskConfig& config) {
  const double length = (b - a).norm();
  if (!(length > 1e-9)) return;
  const Eigen::Vector2d axis = (b - a) / length;
  const double marks = radius + config.margin, halo = marks + footprint;
  const Eigen::Vector2d reach = Eigen::Vector2d::Constant(radius + halo);
  ClearCells(grid, a.cwiseMin(b) - reach, a.cwiseMax(b) + reach, [&](const Eigen::Vector2d& c, std::uint8_t cost) {
    const Eigen::Vector2d p = c - a;
    const double along = p.dot(axis), across = std::abs(p.x() * axis.y() - p.y() * axis.x());
    return along >= -radius && along <= length + radius && across <= (cost == cost::kLethal ? marks : halo);
  });
}

}  // namespace bipednav::nav
