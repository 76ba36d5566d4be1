#include "nav/planning/teb/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nav/common/cost_values.hpp"

namespace bipednav::planning {

double PointClearance(const Eigen::Vector2d& p, double t, const ObstacleList& obstacles, double dynamic_horizon) {
  double best = std::numeric_limits<double>::infinity();
  for (const TebObstacle& o : obstacles) {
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
  if (const auto c = grid.geometry.WorldToCell(x, y); c && cost::IsLethal(grid.At(*c))) return false;
  return CircleFree(grid, Eigen::Vector2d(x, y), r);
}

int FirstCostmapCollision(const CostGrid& grid, const Band& band, int num_poses, double r) {
  const int last = std::min(num_poses, band.NumPoses() - 1);
  const double step = std::max(grid.geometry.resolution, 0.02);
  if (!FootprintFree(grid, band.X(0), band.Y(0), r)) return -1;
  for (int k = 1; k <= last; ++k) {
    const Eigen::Vector2d a = band.Position(k - 1), b = band.Position(k);
    const bool free = AllSweptSamples(a, b, step, /*include_start=*/false,
                                      [&](const Eigen::Vector2d& p) { return FootprintFree(grid, p.x(), p.y(), r); });
    if (!free) return k;
  }
  return -1;
}

}  // namespace bipednav::planning
