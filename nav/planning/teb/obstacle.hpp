// Obstacles seen by the TEB planner: circles in the world (odometry/map) frame, optionally moving
// with a constant velocity (the mapping's dynamic-obstacle report). A moving obstacle's position
// at band time t (seconds from now) is predicted as position + velocity * t.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace bipednav::planning {

struct TebObstacle {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, world frame, centre
  double radius = 0.0;                                 // m (0: a point, e.g. a costmap cell)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s, world frame

  bool IsDynamic() const { return velocity.squaredNorm() > 0.0; }
  /// Constant-velocity prediction t seconds ahead.
  Eigen::Vector2d PositionAt(double t) const { return position + velocity * t; }
};

using ObstacleList = std::vector<TebObstacle>;

}  // namespace bipednav::planning
