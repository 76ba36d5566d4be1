#include "nav/planning/teb/costgrid_obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace bipednav::planning {

Result<void> Validate(const CostGridObstacleConfig& c) {
  if (!(c.max_radius > 0.0)) return MakeError("max_radius must be > 0");
  if (!(c.decimation_size > 0.0)) return MakeError("decimation_size must be > 0");
  if (c.max_points < 1) return MakeError("max_points must be >= 1");
  if (c.lethal_threshold == 0 || c.lethal_threshold == cost::kNoInformation) {
    return MakeError("lethal_threshold must be in [1, 254]");
  }
  return {};
}

Result<CostGridObstacleExtractor> CostGridObstacleExtractor::Create(const CostGridObstacleConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return CostGridObstacleExtractor(c);
}

ObstacleList CostGridObstacleExtractor::Extract(const CostGrid& grid, const Pose2D& robot) const {
  const GridGeometry& g = grid.geometry;
  const double r = config_.max_radius;
  const Cell lo = g.WorldToCellUnchecked(robot.x - r, robot.y - r);
  const Cell hi = g.WorldToCellUnchecked(robot.x + r, robot.y + r);
  // Buckets of whole cells, aligned with the grid.
  const int cells_per_bucket = std::max(1, static_cast<int>(std::lround(config_.decimation_size / g.resolution)));
  struct Acc { double sx = 0, sy = 0, minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300; int n = 0; };
  std::map<std::pair<int, int>, Acc> buckets;  // ordered: deterministic
  for (int j = std::max(lo.j, 0); j <= std::min(hi.j, g.height - 1); ++j) {
    for (int i = std::max(lo.i, 0); i <= std::min(hi.i, g.width - 1); ++i) {
      const std::uint8_t v = grid.At(Cell{i, j});
      if (v < config_.lethal_threshold || v == cost::kNoInformation) continue;
      const double x = g.CellCenterX(i), y = g.CellCenterY(j);
      if (std::hypot(x - robot.x, y - robot.y) > r) continue;
      const std::pair<int, int> key{i / cells_per_bucket, j / cells_per_bucket};
      Acc& a = buckets[key];
      a.sx += x; a.sy += y; ++a.n;
      a.minx = std::min(a.minx, x); a.maxx = std::max(a.maxx, x);
      a.miny = std::min(a.miny, y); a.maxy = std::max(a.maxy, y);
    }
  }
  struct Item { double dist; TebObstacle o; };
  std::vector<Item> items;
  for (const auto& [key, a] : buckets) {
    TebObstacle o;
    o.position = {a.sx / a.n, a.sy / a.n};
    // Radius covering the member cells (centres ± half a cell) around the centroid.
    const double hx = std::max(a.maxx - o.position.x(), o.position.x() - a.minx) + 0.5 * g.resolution;
    const double hy = std::max(a.maxy - o.position.y(), o.position.y() - a.miny) + 0.5 * g.resolution;
    o.radius = std::hypot(hx, hy);
    items.push_back({std::hypot(o.position.x() - robot.x, o.position.y() - robot.y), o});
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.dist < b.dist; });
  ObstacleList out;
  for (const Item& it : items) {
    if (static_cast<int>(out.size()) >= config_.max_points) break;
    out.push_back(it.o);
  }
  return out;
}

}  // namespace bipednav::planning
