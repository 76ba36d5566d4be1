#include "sim/reachability/clearance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/scenario/footprint.hpp"
#include "sim/scenario/obstacle_motion.hpp"

namespace bipednav::sim {
namespace {

double PolylineLength(const std::vector<Eigen::Vector2d>& w) {
  double length = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) length += (w[i] - w[i - 1]).norm();
  return length;
}

/// Radius (m) of a disc around the obstacle's centre that holds its whole shape.
double Extent(const Obstacle& o) {
  return o.shape == ObstacleShape::kCylinder ? o.radius : 0.5 * o.size.norm();
}

}  // namespace

std::vector<PlacedObstacle> BlockingObstacles(const Scenario& s) {
  std::vector<PlacedObstacle> out;
  for (const Obstacle& o : s.obstacles) {
    if (o.appear >= s.duration) continue;  // never exists during the run
    if (!o.is_dynamic()) {
      out.push_back({o, o.xy});
      continue;
    }
    const ObstacleMotion& m = *o.motion;
    if (m.mode != MotionMode::kOnce) continue;
    const double arrival = m.start + PolylineLength(m.waypoints) / m.speed;
    if (arrival < s.duration && o.vanish >= s.duration) out.push_back({o, m.waypoints.back()});
  }
  return out;
}

ClearanceField::ClearanceField(std::optional<Walls> walls, std::vector<PlacedObstacle> obstacles)
    : walls_(std::move(walls)), obstacles_(std::move(obstacles)) {}

ClearanceField ClearanceField::ForScenario(const Scenario& s) { return ClearanceField(s.walls, BlockingObstacles(s)); }

double ClearanceField::At(const Eigen::Vector2d& p) const {
  double c = walls_ ? DistanceInsideWalls(*walls_, p) : std::numeric_limits<double>::infinity();
  for (const PlacedObstacle& o : obstacles_) c = std::min(c, DistanceToObstacle(o.obstacle, o.center, p));
  return c;
}

PlanarBounds ClearanceField::SearchBounds(const std::vector<Eigen::Vector2d>& points, double margin) const {
  if (walls_) return {walls_->min, walls_->max};
  PlanarBounds b{Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()),
                 Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity())};
  for (const Eigen::Vector2d& p : points) {
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  }
  for (const PlacedObstacle& o : obstacles_) {
    const double e = Extent(o.obstacle);
    b.min = b.min.cwiseMin(o.center - Eigen::Vector2d::Constant(e));
    b.max = b.max.cwiseMax(o.center + Eigen::Vector2d::Constant(e));
  }
  b.min -= Eigen::Vector2d::Constant(margin);
  b.max += Eigen::Vector2d::Constant(margin);
  return b;
}

}  // namespace bipednav::sim
