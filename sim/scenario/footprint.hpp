// Planar footprint geometry for scenario validation: how far a point is from an obstacle's
// ground-plane shape (a disc for a cylinder, a rotated rectangle for a box).
// Units: metres, radians; world frame.
#pragma once

#include <Eigen/Core>

#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

/// Distance (m) from `point` to the shape of `obstacle` centred at `center` (its `yaw` applies to
/// boxes); 0 when the point is inside the shape.
double DistanceToObstacle(const Obstacle& obstacle, const Eigen::Vector2d& center,
                          const Eigen::Vector2d& point);

/// Distance (m) from `point` to the nearest wall of the room, negative when outside it.
double DistanceInsideWalls(const Walls& walls, const Eigen::Vector2d& point);

}  // namespace bipednav::sim
