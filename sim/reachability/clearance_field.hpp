// The ground-truth occupancy of a scenario as a clearance field: the distance from a point to the
// nearest wall or blocking obstacle. Units: metres; world frame (x forward, y left).
//
// Blocking obstacles are those a route must go around for good (BlockingObstacles below):
//  - every static obstacle that exists at any time before `duration` (conservatively, also one
//    that appears late or vanishes early);
//  - every dynamic obstacle with `mode: once` at its last waypoint, when it gets there before
//    `duration` and does not vanish before `duration` (it rests there for the rest of the run,
//    e.g. a pedestrian that stops in the robot's path).
// Dynamic obstacles that keep moving (loop, pingpong), that vanish before the run ends, or that
// wait at their first waypoint before they start only block for a while; a route search ignores
// them (waiting or weaving around them is the navigator's job).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

/// An obstacle's ground-plane shape at a fixed position (m, world frame).
struct PlacedObstacle {
  Obstacle obstacle;       // shape, radius or size, yaw
  Eigen::Vector2d center;  // where it stands
};

/// The obstacles of `scenario` that block a route for good (rules above).
std::vector<PlacedObstacle> BlockingObstacles(const Scenario& scenario);

/// Axis-aligned planar bounds (m, world frame).
struct PlanarBounds {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
};

class ClearanceField {
 public:
  ClearanceField(std::optional<Walls> walls, std::vector<PlacedObstacle> obstacles);
  /// The field of `scenario`'s walls and blocking obstacles.
  static ClearanceField ForScenario(const Scenario& scenario);

  /// Distance (m) from `p` to the nearest wall or obstacle surface: 0 inside an obstacle,
  /// negative outside the walls, +infinity with neither walls nor obstacles. 1-Lipschitz in `p`.
  double At(const Eigen::Vector2d& p) const;

  const std::optional<Walls>& walls() const { return walls_; }
  const std::vector<PlacedObstacle>& obstacles() const { return obstacles_; }

  /// The region a route search covers: the walls, or without walls the box around `points` and
  /// every obstacle grown by `margin` on each side.
  PlanarBounds SearchBounds(const std::vector<Eigen::Vector2d>& points, double margin) const;

 private:
  std::optional<Walls> walls_;
  std::vector<PlacedObstacle> obstacles_;
};

}  // namespace bipednav::sim
