#include "sim/reachability/route_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "sim/input/yaml_reader.hpp"

namespace bipednav::sim {
namespace {

using yaml::FormatNumber;

std::string Point(const Eigen::Vector2d& p) { return "[" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + "]"; }

/// The grid of cell centres over the search bounds and which of them are free.
class FreeGrid {
 public:
  FreeGrid(const ClearanceField& field, const PlanarBounds& b, double res, double r) : origin_(b.min), res_(res) {
    nx_ = std::max(1, static_cast<int>(std::floor((b.max.x() - b.min.x()) / res)));
    ny_ = std::max(1, static_cast<int>(std::floor((b.max.y() - b.min.y()) / res)));
    const double need = r + res * std::sqrt(2.0) / 2.0;
    free_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) free_[Index(i, j)] = field.At(Center(i, j)) >= need ? 1 : 0;
    }
  }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  std::size_t Index(int i, int j) const { return static_cast<std::size_t>(j) * nx_ + i; }
  bool Inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx_ && j < ny_; }
  bool Free(int i, int j) const { return Inside(i, j) && free_[Index(i, j)] != 0; }
  Eigen::Vector2d Center(int i, int j) const { return origin_ + res_ * Eigen::Vector2d(i + 0.5, j + 0.5); }
  Eigen::Vector2i CellOf(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor((p.x() - origin_.x()) / res_)),
            static_cast<int>(std::floor((p.y() - origin_.y()) / res_))};
  }

 private:
  Eigen::Vector2d origin_;
  double res_;
  int nx_ = 0, ny_ = 0;
  std::vector<unsigned char> free_;
};

/// Free cells near `p` that a clear straight segment joins to `p`, nearest first.
std::vector<std::size_t> Anchors(const FreeGrid& g, const ClearanceField& field, const Eigen::Vector2d& p, double r,
                                 double step) {
  std::vector<std::pair<double, std::size_t>> found;
  const Eigen::Vector2i c = g.CellOf(p);
  const int reach = 4;
  for (int dj = -reach; dj <= reach; ++dj) {
    for (int di = -reach; di <= reach; ++di) {
      const int i = c.x() + di, j = c.y() + dj;
      if (!g.Free(i, j)) continue;
      const Eigen::Vector2d q = g.Center(i, j);
      if (SegmentClear(field, p, q, r, step)) found.push_back({(q - p).norm(), g.Index(i, j)});
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<std::size_t> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

/// 8-connected A* from any of `starts` to any of `goals` (octile heuristic to `to`); the cell
/// indices of the route, empty when none exists.
std::vector<std::size_t> AStar(const FreeGrid& g, const std::vector<std::size_t>& starts,
                               const std::vector<std::size_t>& goals, const Eigen::Vector2d& from,
                               const Eigen::Vector2d& to, double res) {
  const std::size_t n = static_cast<std::size_t>(g.nx()) * g.ny();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(n, inf);
  std::vector<std::size_t> parent(n, n);
  std::vector<unsigned char> is_goal(n, 0), closed(n, 0);
  for (std::size_t k : goals) is_goal[k] = 1;
  auto h = [&](std::size_t k) {
    const Eigen::Vector2d d = (g.Center(static_cast<int>(k % g.nx()), static_cast<int>(k / g.nx())) - to).cwiseAbs();
    return std::max(d.x(), d.y()) + (std::sqrt(2.0) - 1.0) * std::min(d.x(), d.y());
  };
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (std::size_t k : starts) {
    const Eigen::Vector2d c = g.Center(static_cast<int>(k % g.nx()), static_cast<int>(k / g.nx()));
    cost[k] = (c - from).norm();
    open.push({cost[k] + h(k), k});
  }
  while (!open.empty()) {
    const std::size_t k = open.top().second;
    open.pop();
    if (closed[k]) continue;
    closed[k] = 1;
    if (is_goal[k]) {
      std::vector<std::size_t> route{k};
      while (parent[route.back()] != n) route.push_back(parent[route.back()]);
      std::reverse(route.begin(), route.end());
      return route;
    }
    const int i = static_cast<int>(k % g.nx()), j = static_cast<int>(k / g.nx());
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || !g.Free(i + di, j + dj)) continue;
        const std::size_t m = g.Index(i + di, j + dj);
        const double c = cost[k] + res * ((di != 0 && dj != 0) ? std::sqrt(2.0) : 1.0);
        if (c < cost[m]) {
          cost[m] = c;
          parent[m] = k;
          open.push({c + h(m), m});
        }
      }
    }
  }
  return {};
}

/// Greedy string pulling: from each kept point, go on along the route while the straight line
/// from it stays clear, and keep the last point so reached. Linear in the route's points.
std::vector<Eigen::Vector2d> PullString(const ClearanceField& field, const std::vector<Eigen::Vector2d>& p, double r,
                                        double step) {
  std::vector<Eigen::Vector2d> out{p.front()};
  std::size_t i = 0;
  while (i + 1 < p.size()) {
    std::size_t j = i + 1;
    while (j + 1 < p.size() && SegmentClear(field, p[i], p[j + 1], r, step)) ++j;
    out.push_back(p[j]);
    i = j;
  }
  return out;
}

}  // namespace

bool SegmentClear(const ClearanceField& field, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r,
                  double step) {
  const double length = (b - a).norm();
  if (length <= field.At(a) - r || length <= field.At(b) - r) return true;  // inside an end's clear disc
  const int samples = std::max(1, static_cast<int>(std::ceil(length / step)));
  const double h = length / samples;
  for (int k = 0; k <= samples; ++k) {
    if (field.At(a + (b - a) * (static_cast<double>(k) / samples)) < r + 0.5 * h) return false;
  }
  return true;
}

Result<Route> FindRoute(const ClearanceField& field, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                        const RouteSearchConfig& config) {
  const double r = config.footprint_radius;
  const double res = config.resolution;
  const double step = res / 5.0;
  if (!(r >= 0.0) || !(res > 0.0)) return MakeError("route search: bad footprint radius or resolution");
  if (SegmentClear(field, from, to, r, step)) return Route{{from, to}, (to - from).norm()};
  const PlanarBounds bounds = field.SearchBounds({from, to}, config.open_margin + r);
  const double cells = (bounds.max.x() - bounds.min.x()) * (bounds.max.y() - bounds.min.y()) / (res * res);
  if (cells > 4e7) return MakeError("route search: the area is too large for a " + FormatNumber(res) + " m grid");
  const FreeGrid grid(field, bounds, res, r);
  const std::vector<std::size_t> starts = Anchors(grid, field, from, r, step);
  if (starts.empty()) {
    return MakeError("the footprint (radius " + FormatNumber(r) + " m) at " + Point(from) +
                     " has no room to move (clearance " + FormatNumber(field.At(from)) + " m)");
  }
  const std::vector<std::size_t> goals = Anchors(grid, field, to, r, step);
  if (goals.empty()) {
    return MakeError("the footprint (radius " + FormatNumber(r) + " m) at " + Point(to) +
                     " has no room to move (clearance " + FormatNumber(field.At(to)) + " m)");
  }
  const std::vector<std::size_t> cells_route = AStar(grid, starts, goals, from, to, res);
  if (cells_route.empty()) {
    return MakeError("no route for the footprint (radius " + FormatNumber(r) + " m) from " + Point(from) + " to " +
                     Point(to) + " around the walls and blocking obstacles");
  }
  std::vector<Eigen::Vector2d> points{from};
  for (std::size_t k : cells_route) points.push_back(grid.Center(static_cast<int>(k % grid.nx()), static_cast<int>(k / grid.nx())));
  points.push_back(to);
  Route route;
  route.points = PullString(field, points, r, step);
  for (std::size_t k = 1; k < route.points.size(); ++k) route.length_m += (route.points[k] - route.points[k - 1]).norm();
  return route;
}

}  // namespace bipednav::sim
