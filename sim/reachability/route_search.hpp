// A route for a disc-shaped robot footprint through a clearance field: A* over a grid of cell
// centres, then shortened by pulling the string (straight shortcuts where they stay clear).
// Units: metres; world frame.
//
// Guarantee (conservative, never a false "route exists"): the field is 1-Lipschitz, so
//  - a cell is free when its centre's clearance is >= r + resolution * sqrt(2) / 2, and every
//    point of a segment between 8-neighbouring free centres is then >= r from everything;
//  - a straight segment is clear when samples every h = resolution / 5 have clearance >= r + h/2,
//    or when it lies inside the disc of radius clearance(a) - r around its end a (how the start
//    and goal, which may sit closer to obstacles than a free centre, join the grid).
// So every point of a returned route keeps the footprint disc of radius r off the obstacles and
// inside the walls. Passages narrower than 2 (r + resolution * sqrt(2) / 2) may be missed.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/reachability/clearance_field.hpp"
#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

struct RouteSearchConfig {
  double footprint_radius = kRobotFootprintRadius;  // m, robot disc r
  double resolution = 0.05;                         // m, grid cell size
  double open_margin = 2.0;  // m around start, goal and obstacles searched when there are no walls
};

struct Route {
  std::vector<Eigen::Vector2d> points;  // from the start to the goal, world frame (m)
  double length_m = 0.0;                // sum of the straight pieces
};

/// The shortest route found from `from` to `to` (error text says which end is enclosed or too
/// tight). Returns the 8-connected A* route after string pulling: close to the true shortest
/// route (within about 2 %: the grid margin and string pulling cost a few centimetres per turn),
/// never shorter than it.
Result<Route> FindRoute(const ClearanceField& field, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                        const RouteSearchConfig& config = {});

/// True when every point of the segment a-b keeps clearance >= r (the sampling rule above).
bool SegmentClear(const ClearanceField& field, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r,
                  double step);

}  // namespace bipednav::sim
