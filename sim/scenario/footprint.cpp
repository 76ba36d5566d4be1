#include "sim/scenario/footprint.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::sim {

double DistanceToObstacle(const Obstacle& obstacle, const Eigen::Vector2d& center,
                          const Eigen::Vector2d& point) {
  const Eigen::Vector2d d = point - center;
  if (obstacle.shape == ObstacleShape::kCylinder) {
    return std::max(0.0, d.norm() - obstacle.radius);
  }
  // Into the box frame: rotate by -yaw.
  const double c = std::cos(obstacle.yaw);
  const double s = std::sin(obstacle.yaw);
  const double lx = c * d.x() + s * d.y();
  const double ly = -s * d.x() + c * d.y();
  const double ex = std::max(0.0, std::abs(lx) - 0.5 * obstacle.size.x());
  const double ey = std::max(0.0, std::abs(ly) - 0.5 * obstacle.size.y());
  return std::hypot(ex, ey);
}

double DistanceInsideWalls(const Walls& walls, const Eigen::Vector2d& point) {
  return std::min({point.x() - walls.min.x(), walls.max.x() - point.x(),
                   point.y() - walls.min.y(), walls.max.y() - point.y()});
}

}  // namespace bipednav::sim
