// Planar geometry of a scenario obstacle at a given state (world frame, m): the radius of the
// circle that holds its footprint, and the nearest point of a box's footprint to a point (the
// point itself when it lies inside). Header only; shared by the pedestrian model and the social
// metrics.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "sim/scenario/obstacle_motion.hpp"
#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

/// A cylinder's radius, or half a box's diagonal.
inline double PlanarRadius(const Obstacle& o) {
  return o.shape == ObstacleShape::kCylinder ? o.radius : 0.5 * o.size.norm();
}

/// The point of box `o` (at state s: centre x, y and yaw) nearest to p; p itself when inside.
inline Eigen::Vector2d NearestPointOfBox(const Obstacle& o, const ObstacleState& s, const Eigen::Vector2d& p) {
  const Eigen::Vector2d c(s.x, s.y);
  const double cy = std::cos(s.yaw), sy = std::sin(s.yaw);
  const Eigen::Vector2d d = p - c;
  const Eigen::Vector2d local(cy * d.x() + sy * d.y(), -sy * d.x() + cy * d.y());
  const Eigen::Vector2d q(std::clamp(local.x(), -0.5 * o.size.x(), 0.5 * o.size.x()),
                          std::clamp(local.y(), -0.5 * o.size.y(), 0.5 * o.size.y()));
  return c + Eigen::Vector2d(cy * q.x() - sy * q.y(), sy * q.x() + cy * q.y());
}

}  // namespace bipednav::sim
