#include "nav/planning/dstar/cell_snap.hpp"

#include <cmath>
#include <cstdlib>

namespace bipednav::planning {

std::optional<Cell> NearestTraversableCell(const CostGrid& map, const TraversalCostModel& model, Cell c,
                                           double max_distance) {
  const GridGeometry& g = map.geometry;
  auto traversable = [&](Cell q) { return g.Contains(q) && model.Traversable(map.At(q)); };
  if (traversable(c)) return c;
  if (!(max_distance >= 0.0) || g.resolution <= 0.0) return std::nullopt;
  const double max_cells = max_distance / g.resolution;
  const int max_ring = static_cast<int>(std::floor(max_cells + 1e-9));
  std::optional<Cell> best;
  long best_d2 = 0;
  // Ring r holds the cells at Chebyshev distance r; their Euclidean distance is in [r, r*sqrt2],
  // so once r*r exceeds the best squared distance found no later ring can do better.
  for (int r = 1; r <= max_ring; ++r) {
    if (best && static_cast<long>(r) * r > best_d2) break;
    for (int dj = -r; dj <= r; ++dj) {
      const bool edge_row = std::abs(dj) == r;
      for (int di = -r; di <= r; di += edge_row ? 1 : 2 * r) {
        const long d2 = static_cast<long>(di) * di + static_cast<long>(dj) * dj;
        if (static_cast<double>(d2) > max_cells * max_cells + 1e-9) continue;
        if (best && d2 >= best_d2) continue;
        const Cell q{c.i + di, c.j + dj};
        if (traversable(q)) {
          best = q;
          best_d2 = d2;
        }
      }
    }
  }
  return best;
}

}  // namespace bipednav::planning
