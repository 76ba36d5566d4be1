#include "sim/worldgen/world_pieces.hpp"

#include <algorithm>
#include <cmath>

#include "sim/scenario/footprint.hpp"

namespace bipednav::sim {

Obstacle Cylinder(const Eigen::Vector2d& xy, double radius, double height) {
  Obstacle o;
  o.shape = ObstacleShape::kCylinder;
  o.xy = xy;
  o.radius = radius;
  o.height = height;
  return o;
}

Obstacle Box(const Eigen::Vector2d& xy, const Eigen::Vector2d& size, double height, double yaw) {
  Obstacle o;
  o.shape = ObstacleShape::kBox;
  o.xy = xy;
  o.size = size;
  o.height = height;
  o.yaw = yaw;
  return o;
}

Obstacle WallPiece(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double thickness, double height) {
  const Eigen::Vector2d d = (b - a).cwiseAbs();
  const Eigen::Vector2d size = d.x() >= d.y() ? Eigen::Vector2d(d.x(), thickness) : Eigen::Vector2d(thickness, d.y());
  return Box(0.5 * (a + b), size, height, 0.0);
}

Obstacle Pedestrian(const std::vector<Eigen::Vector2d>& waypoints, double speed, double start, bool leaves) {
  Obstacle o = Cylinder(waypoints.front(), kPedestrianRadius, kPedestrianHeight);
  o.motion = ObstacleMotion{waypoints, speed, start, MotionMode::kOnce};
  if (leaves) {
    double length = 0.0;
    for (std::size_t i = 1; i < waypoints.size(); ++i) length += (waypoints[i] - waypoints[i - 1]).norm();
    // Rounded up to the writer's millisecond so the file's value is not earlier than the arrival.
    o.vanish = std::ceil((start + length / speed) * 1000.0 + 1.0) / 1000.0;
  }
  return o;
}

Obstacle PacingPedestrian(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double speed, double start) {
  Obstacle o = Cylinder(a, kPedestrianRadius, kPedestrianHeight);
  o.motion = ObstacleMotion{{a, b}, speed, start, MotionMode::kPingpong};
  return o;
}

double BoundingRadius(const Obstacle& o) {
  return o.shape == ObstacleShape::kCylinder ? o.radius : 0.5 * o.size.norm();
}

double BoundingGap(const Obstacle& a, const Obstacle& b) {
  return (a.xy - b.xy).norm() - BoundingRadius(a) - BoundingRadius(b);
}

bool PathClear(const std::vector<Eigen::Vector2d>& polyline, double radius, const Scenario& world) {
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i - 1], b = polyline[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.02)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      if (world.walls && DistanceInsideWalls(*world.walls, p) < radius) return false;
      for (const Obstacle& o : world.obstacles) {
        if (!o.is_dynamic() && DistanceToObstacle(o, o.xy, p) < radius) return false;
      }
    }
  }
  return true;
}

}  // namespace bipednav::sim
