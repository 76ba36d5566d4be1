// Brute-force references for the mapping tests: a plain obstacle layer (every ray traced, no
// de-duplication), inflation by exhaustive nearest-lethal search, and a world-aligned grid diff.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/mapping/bresenham.hpp"
#include "nav/mapping/inflation_layer.hpp"
#include "nav/mapping/obstacle_layer.hpp"

namespace bipednav::mapping::reference {

/// Applies observations to per-cell states (kNoInformation / kFree / kLethal) as documented in
/// obstacle_layer.hpp: all clearing first, then all marking.
inline void ApplyObservations(const GridGeometry& g, const ObstacleLayerConfig& c, const std::vector<Observation>& obs,
                              std::vector<std::uint8_t>* state) {
  for (const Observation& o : obs) {
    const Cell oc = g.WorldToCellUnchecked(o.origin.x(), o.origin.y());
    auto ray = [&](const Eigen::Vector3f& p, bool include_end) {
      double ex = p.x(), ey = p.y();
      const double len = std::hypot(ex - o.origin.x(), ey - o.origin.y());
      if (len > c.raytrace_max_range) {
        ex = o.origin.x() + (ex - o.origin.x()) * c.raytrace_max_range / len;
        ey = o.origin.y() + (ey - o.origin.y()) * c.raytrace_max_range / len;
        include_end = true;
      }
      const Cell end = g.WorldToCellUnchecked(ex, ey);
      TraceLine(oc, end, [&](const Cell& cell) {
        if ((include_end || cell != end) && g.Contains(cell)) (*state)[g.Index(cell)] = cost::kFree;
      });
    };
    for (const auto& p : o.free_points) ray(p, true);
    for (const auto& p : o.obstacles) ray(p, false);
  }
  for (const Observation& o : obs) {
    for (const auto& p : o.obstacles) {
      if (std::hypot(p.x() - o.origin.x(), p.y() - o.origin.y()) > c.obstacle_max_range) continue;
      const Cell cell = g.WorldToCellUnchecked(p.x(), p.y());
      if (g.Contains(cell)) (*state)[g.Index(cell)] = cost::kLethal;
    }
  }
}

/// Master grid from obstacle states: lethal/free/unknown_cost, then (optionally) inflation by
/// exhaustive search of the nearest lethal cell for every cell.
inline CostGrid Compose(const GridGeometry& g, const std::vector<std::uint8_t>& state, std::uint8_t unknown_cost,
                        const InflationLayerConfig* inflation) {
  CostGrid out(g, cost::kFree);
  std::vector<Cell> lethal;
  for (std::size_t k = 0; k < state.size(); ++k) {
    out.cells[k] = state[k] == cost::kLethal ? cost::kLethal : (state[k] == cost::kFree ? cost::kFree : unknown_cost);
    if (state[k] == cost::kLethal) lethal.push_back(g.CellOf(k));
  }
  if (inflation == nullptr || lethal.empty()) return out;
  for (std::size_t k = 0; k < out.cells.size(); ++k) {
    const Cell c = g.CellOf(k);
    double best = std::numeric_limits<double>::infinity();
    for (const Cell& l : lethal) best = std::min(best, std::hypot(c.i - l.i, c.j - l.j) * g.resolution);
    const std::uint8_t inflated = InflationCost(best, *inflation);
    std::uint8_t& v = out.cells[k];
    if (v == cost::kNoInformation) {
      if (inflated >= cost::kInscribed) v = inflated;
    } else {
      v = std::max(v, inflated);
    }
  }
  return out;
}

/// Cells of `after` whose cost differs from the same world cell of `before` (missing → fill).
inline std::vector<Cell> WorldDiff(const CostGrid& before, const CostGrid& after, std::uint8_t fill) {
  std::vector<Cell> out;
  const GridGeometry& a = after.geometry;
  for (int j = 0; j < a.height; ++j) {
    for (int i = 0; i < a.width; ++i) {
      const Cell b = before.geometry.WorldToCellUnchecked(a.CellCenterX(i), a.CellCenterY(j));
      const std::uint8_t was = before.geometry.Contains(b) ? before.At(b) : fill;
      if (after.At(Cell{i, j}) != was) out.push_back(Cell{i, j});
    }
  }
  return out;
}

inline bool SameCells(std::vector<Cell> a, std::vector<Cell> b) {
  auto less = [](const Cell& x, const Cell& y) { return x.j != y.j ? x.j < y.j : x.i < y.i; };
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  return a == b;
}

}  // namespace bipednav::mapping::reference
