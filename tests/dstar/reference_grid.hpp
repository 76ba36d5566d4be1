// Independent truth for the D* Lite tests: a plain Dijkstra (forward, start -> goal) written from
// the documented cost model (traversal_cost.hpp file comment) without using the planner's code,
// path validation, and seeded random grids.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "nav/common/cost_grid.hpp"

namespace bipednav::testing {

struct RefCostModel {
  std::uint8_t lethal_threshold = 253;
  bool unknown_is_free = true;
  double weight = 2.0;

  double Factor(std::uint8_t c) const {
    if (c == 255) return unknown_is_free ? 1.0 : std::numeric_limits<double>::infinity();
    if (c >= lethal_threshold) return std::numeric_limits<double>::infinity();
    return 1.0 + weight * static_cast<double>(std::min<int>(c, 252)) / 252.0;
  }
  bool Free(const CostGrid& m, Cell c) const { return m.geometry.Contains(c) && std::isfinite(Factor(m.At(c))); }

  /// Cost of the move a -> b (8-neighbours); +inf if not allowed.
  double Move(const CostGrid& m, Cell a, Cell b) const {
    const int di = b.i - a.i, dj = b.j - a.j;
    if (std::abs(di) > 1 || std::abs(dj) > 1 || (di == 0 && dj == 0)) return std::numeric_limits<double>::infinity();
    if (!Free(m, a) || !Free(m, b)) return std::numeric_limits<double>::infinity();
    const bool diagonal = di != 0 && dj != 0;
    if (diagonal && (!Free(m, Cell{b.i, a.j}) || !Free(m, Cell{a.i, b.j}))) {
      return std::numeric_limits<double>::infinity();
    }
    const double len = diagonal ? std::sqrt(2.0) : 1.0;
    return m.geometry.resolution * len * 0.5 * (Factor(m.At(a)) + Factor(m.At(b)));
  }
};

/// Optimal start -> goal cost by Dijkstra; +inf if unreachable.
inline double DijkstraCost(const CostGrid& m, const RefCostModel& model, Cell start, Cell goal) {
  const GridGeometry& g = m.geometry;
  std::vector<double> dist(g.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  if (!model.Free(m, start) || !model.Free(m, goal)) return std::numeric_limits<double>::infinity();
  dist[g.Index(start)] = 0.0;
  open.push({0.0, g.Index(start)});
  while (!open.empty()) {
    const auto [d, idx] = open.top();
    open.pop();
    if (d > dist[idx]) continue;
    const Cell u = g.CellOf(idx);
    if (u == goal) return d;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const Cell v{u.i + di, u.j + dj};
        const double c = model.Move(m, u, v);
        if (!std::isfinite(c)) continue;
        const std::size_t vi = g.Index(v);
        if (d + c < dist[vi]) {
          dist[vi] = d + c;
          open.push({dist[vi], vi});
        }
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

/// Empty string if `cells` is a valid path start -> goal whose move costs sum to `cost` (1e-9
/// relative); otherwise what is wrong.
inline std::string ValidatePath(const CostGrid& m, const RefCostModel& model, const std::vector<Cell>& cells,
                                Cell start, Cell goal, double cost) {
  if (cells.empty()) return "empty path";
  if (cells.front() != start) return "path does not begin at the start cell";
  if (cells.back() != goal) return "path does not end at the goal cell";
  double sum = 0.0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (!model.Free(m, cells[k])) return "path cell " + std::to_string(k) + " is not traversable";
    if (k == 0) continue;
    const double c = model.Move(m, cells[k - 1], cells[k]);
    if (!std::isfinite(c)) return "move " + std::to_string(k) + " is not an allowed 8-neighbour move";
    sum += c;
  }
  if (std::abs(sum - cost) > 1e-9 * std::max(1.0, std::abs(cost))) {
    return "move costs sum to " + std::to_string(sum) + " but reported " + std::to_string(cost);
  }
  return "";
}

/// Random costmap: lethal blobs, inscribed/inflated cells and unknown cells.
inline CostGrid RandomGrid(std::mt19937_64& rng, int width, int height, double obstacle_density) {
  GridGeometry g;
  g.resolution = 0.1;
  g.origin_x = -1.0;
  g.origin_y = 2.0;
  g.width = width;
  g.height = height;
  CostGrid m(g, 0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> cost(1, 252);
  for (auto& c : m.cells) {
    const double r = u(rng);
    if (r < obstacle_density) {
      c = 254;
    } else if (r < obstacle_density * 1.2) {
      c = 253;
    } else if (r < obstacle_density * 1.2 + 0.25) {
      c = static_cast<std::uint8_t>(cost(rng));
    } else if (r < obstacle_density * 1.2 + 0.35) {
      c = 255;
    }
  }
  return m;
}

}  // namespace bipednav::testing
