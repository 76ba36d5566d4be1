#include "nav/planning/teb/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nav/common/cost_values.hpp"

namespace bipednav::planning {

double PointClearance(const Eigen::Vector2d& p, double t, const ObstacleList& obstacles, double dynamic_horizon) {
  double best = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : obstacles) {
    if (t > dynamic_horizon && o.IsDynamic()) continue;
    best = std::min(best, (p - o.PositionAt(t)).norm() - o.radius);
  }
  return best;
}

double BandClearance(const Band& band, const ObstacleList& obstacles, double step, double dynamic_horizon) {
  double best = std::numeric_limits<double>::infinity();
  double t = 0.0;
  for (int k = 0; k < band.NumSegments(); ++k) {
    const Eigen::Vector2d a = band.Position(k), b = band.Position(k + 1);
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int i = 1; i <= pieces; ++i) {
      const double u = static_cast<double>(i) / pieces;
      best = std::min(best, PointClearance(a + u * (b - a), t + u * band.Dt(k), obstacles, dynamic_horizon));
    }
    t += band.Dt(k);
  }
  return best;
}

bool BandCollisionFree(const Band& band, const ObstacleList& obstacles, double footprint_radius,
                       double dynamic_horizon) {
  if (obstacles.empty()) return true;
  const double start = PointClearance(band.Position(0), 0.0, obstacles);
  const double end = PointClearance(band.Position(band.NumPoses() - 1), 0.0, obstacles);
  const double need = std::min({footprint_radius, start, end});
  return BandClearance(band, obstacles, 0.05, dynamic_horizon) >= need - 1e-9;
}

bool FootprintFree(const CostGrid& grid, double x, double y, double r) {
  const GridGeometry& g = grid.geometry;
  if (const auto c = g.WorldToCell(x, y); c && cost::IsLethal(grid.At(*c))) return false;
  const Cell lo = g.WorldToCellUnchecked(x - r, y - r);
  const Cell hi = g.WorldToCellUnchecked(x + r, y + r);
  for (int j = std::max(lo.j, 0); j <= std::min(hi.j, g.height - 1); ++j) {
    for (int i = std::max(lo.i, 0); i <= std::min(hi.i, g.width - 1); ++i) {
      if (grid.At(Cell{i, j}) != cost::kLethal) continue;
      const double dx = g.CellCenterX(i) - x, dy = g.CellCenterY(j) - y;
      if (dx * dx + dy * dy <= r * r) return false;
    }
  }
  return true;
}

int FirstCostmapCollision(const CostGrid& grid, const Band& band, int num_poses, double r) {
  const int last = std::min(num_poses, band.NumPoses() - 1);
  const double step = std::max(grid.geometry.resolution, 0.02);
  if (!FootprintFree(grid, band.X(0), band.Y(0), r)) return -1;
  for (int k = 1; k <= last; ++k) {
    const Eigen::Vector2d a = band.Position(k - 1), b = band.Position(k);
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int i = 1; i <= pieces; ++i) {
      const Eigen::Vector2d p = a + (static_cast<double>(i) / pieces) * (b - a);
      if (!FootprintFree(grid, p.x(), p.y(), r)) return k;
    }
  }
  return -1;
}

}  // namespace bipednav::planning
