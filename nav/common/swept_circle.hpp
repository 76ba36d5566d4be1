// The one footprint traversal of a costmap, and the one rule for what "free" means there. Used by
// TEB's feasibility check (nav/planning/teb/feasibility.hpp) and by the executive's free-space
// oracle (nav/navigator/costmap_free_space.hpp).
//
// Traversal: a circle of radius r (m) whose centre moves along the segment a → b is sampled at
// most `step` metres apart: pieces = max(1, ceil(|b − a| / step)), sample i at
// a + (i / pieces)(b − a) for i = 1 … pieces (i = 0, the start, too when asked). The cells under
// the circle at a sample are those whose centre lies within r of it (the lattice approximation of
// the disc), cells outside the map included.
// Rule: a cell is free for the footprint when it lies in the map and its cost is neither lethal
// (cost::kLethal) nor never observed (cost::kNoInformation); a cell outside the map counts as
// never observed. Inscribed and inflated cells are free: the circle is the footprint itself.
// (Before this rule TEB counted never-observed and outside cells as free and the executive did
// not; the costmaps bipednav builds by default hold no never-observed cells, and TEB checks only
// the first band poses, well inside the rolling local window.)
// Frame: the grid's (odometry), metres.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "nav/common/cost_grid.hpp"
#include "nav/common/cost_values.hpp"

namespace bipednav {

/// Whether `cell` is free for the footprint (the rule above).
inline bool FootprintCellFree(const CostGrid& grid, const Cell& cell) {
  if (!grid.geometry.Contains(cell)) return false;
  const std::uint8_t v = grid.At(cell);
  return v != cost::kLethal && v != cost::kNoInformation;
}

/// Whether every cell under a circle of radius r (m) centred at p is free.
inline bool CircleFree(const CostGrid& grid, const Eigen::Vector2d& p, double r) {
  const GridGeometry& g = grid.geometry;
  const Cell lo = g.WorldToCellUnchecked(p.x() - r, p.y() - r);
  const Cell hi = g.WorldToCellUnchecked(p.x() + r, p.y() + r);
  for (int j = lo.j; j <= hi.j; ++j) {
    for (int i = lo.i; i <= hi.i; ++i) {
      const double dx = g.CellCenterX(i) - p.x(), dy = g.CellCenterY(j) - p.y();
      if (dx * dx + dy * dy > r * r) continue;
      if (!FootprintCellFree(grid, Cell{i, j})) return false;
    }
  }
  return true;
}

/// The samples of the segment a → b (see the header comment; the start only with
/// include_start), in order: true when `free(p)` holds at every one, false at the first that fails.
template <typename FreeAt>
bool AllSweptSamples(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double step, bool include_start,
                     FreeAt&& free) {
  const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int i = include_start ? 0 : 1; i <= pieces; ++i) {
    if (!free(Eigen::Vector2d(a + (static_cast<double>(i) / pieces) * (b - a)))) return false;
  }
  return true;
}

/// Whether the circle of radius r swept from a to b is free at every sample.
inline bool SweptCircleFree(const CostGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r,
                            double step, bool include_start) {
  return AllSweptSamples(a, b, step, include_start, [&](const Eigen::Vector2d& p) { return CircleFree(grid, p, r); });
}

}  // namespace bipednav
