// Building blocks the scenario families share: obstacles of the scenario file's shapes, wall
// pieces, pedestrians on waypoint motion, and simple spacing tests. Units: metres, seconds,
// radians; world frame.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

/// Radius of a pedestrian's cylinder (m) and its height (m), as in scenarios/crossing_pedestrians.
inline constexpr double kPedestrianRadius = 0.25;
inline constexpr double kPedestrianHeight = 1.7;

Obstacle Cylinder(const Eigen::Vector2d& xy, double radius, double height);
Obstacle Box(const Eigen::Vector2d& xy, const Eigen::Vector2d& size, double height, double yaw);
/// An axis-aligned wall piece of `thickness` from `a` to `b` (a and b share x or y).
Obstacle WallPiece(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double thickness, double height);

/// A pedestrian walking `waypoints` at `speed` from time `start` (mode once). With `leaves` it
/// vanishes when it reaches the last waypoint (it walked out of the scene); otherwise it stays
/// there.
Obstacle Pedestrian(const std::vector<Eigen::Vector2d>& waypoints, double speed, double start, bool leaves);
/// A pedestrian pacing between two points for the whole run (mode pingpong).
Obstacle PacingPedestrian(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double speed, double start);

/// Radius (m) of the smallest disc around the obstacle's centre that holds its shape.
double BoundingRadius(const Obstacle& o);

/// Gap (m) between the bounding discs of two static obstacles (a lower bound of the true gap).
double BoundingGap(const Obstacle& a, const Obstacle& b);

/// True when a disc of `radius` moved along the polyline stays inside `walls` (if any) and off the
/// static obstacles of `obstacles`, sampled every 2 cm.
bool PathClear(const std::vector<Eigen::Vector2d>& polyline, double radius, const Scenario& world);

}  // namespace bipednav::sim
