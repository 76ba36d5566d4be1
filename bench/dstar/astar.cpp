#include "bench/dstar/astar.hpp"

#include <algorithm>
#include <queue>

namespace bipednav::bench {

using planning::kInfCost;
using planning::kNeighbourDi;
using planning::kNeighbourDj;

AStarResult AStar::Plan(const CostGrid& map, Cell start, Cell goal) {
  const GridGeometry& geo = map.geometry;
  const std::size_t n = geo.size();
  if (g_.size() != n) {
    g_.assign(n, kInfCost);
    parent_.assign(n, 0);
    seen_.assign(n, 0);
    closed_.assign(n, 0);
    generation_ = 0;
  }
  if (++generation_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  AStarResult out;
  if (!geo.Contains(start) || !geo.Contains(goal) || !model_.Traversable(map.At(start)) ||
      !model_.Traversable(map.At(goal))) {
    return out;
  }
  const double side = planning::QuantizeCost(geo.resolution);
  const double diag = planning::QuantizeCost(geo.resolution * planning::kSqrt2);
  auto h = [&](Cell c) {
    return planning::TraversalCostModel::Octile(std::abs(c.i - goal.i), std::abs(c.j - goal.j), side, diag);
  };
  struct Item {
    double f, g;
    std::uint32_t v;
    bool operator<(const Item& o) const { return f > o.f || (f == o.f && g < o.g); }  // max-heap -> min f, max g
  };
  std::priority_queue<Item> open;
  const auto s = static_cast<std::uint32_t>(geo.Index(start));
  const auto t = static_cast<std::uint32_t>(geo.Index(goal));
  g_[s] = 0.0;
  seen_[s] = generation_;
  open.push({h(start), 0.0, s});
  while (!open.empty()) {
    const Item top = open.top();
    open.pop();
    if (closed_[top.v] == generation_ || top.g > g_[top.v]) continue;
    closed_[top.v] = generation_;
    ++out.expansions;
    if (top.v == t) break;
    const Cell u = geo.CellOf(top.v);
    for (int d = 0; d < 8; ++d) {
      const double c = model_.EdgeCost(map.cells.data(), geo, u, d);
      if (c == kInfCost) continue;
      const Cell w{u.i + kNeighbourDi[d], u.j + kNeighbourDj[d]};
      const auto wv = static_cast<std::uint32_t>(geo.Index(w));
      if (closed_[wv] == generation_) continue;
      const double ng = top.g + c;
      if (seen_[wv] != generation_ || ng < g_[wv]) {
        seen_[wv] = generation_;
        g_[wv] = ng;
        parent_[wv] = top.v;
        open.push({ng + h(w), ng, wv});
      }
    }
  }
  if (closed_[t] != generation_) return out;
  out.found = true;
  out.cost = g_[t];
  for (std::uint32_t v = t;; v = parent_[v]) {
    out.path.push_back(geo.CellOf(v));
    if (v == s) break;
  }
  std::reverse(out.path.begin(), out.path.end());
  return out;
}

}  // namespace bipednav::bench
