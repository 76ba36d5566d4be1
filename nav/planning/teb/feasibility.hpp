// Collision checks of a band, used to decide whether a trajectory may be executed.
//  - Against the obstacle list: the clearance (distance from the robot centre to the obstacle
//    surface, moving obstacles at their predicted position at that band time) sampled along
//    every segment; the band is collision-free when it never gets closer than
//    min(footprint_radius, clearance at the start, clearance at the end), both with moving
//    obstacles where they are now — so a robot already too close may back off, and a goal in a
//    tight spot (a corner 0.5 m from two walls, whose marks the map may have thickened by a
//    cell) stays reachable as close as it allows.
//    Moving obstacles count only up to dynamic_horizon seconds of band time: a constant-velocity
//    prediction of a pedestrian is a guess (it turns, stops, reverses), and a band that must
//    dodge every guess is declared infeasible, which stops the robot, often in the pedestrian's
//    way. TebConfig's default horizon is 0 (teb_local_planner's rule: feasibility is judged on
//    where things are now, the optimiser alone weighs the prediction). Measured on
//    scenarios/crossing_pedestrians.yaml, seeds 11-13: horizon 0 succeeds with 0.22-0.27 m
//    clearance, horizons 1-3 s collide each time (the robot stops in the walking lane).
//  - Against the local costmap (teb_local_planner's feasibility_check_no_poses): the footprint
//    circle swept over the first poses must be free by the one footprint rule of
//    nav/common/swept_circle.hpp (no lethal or never-observed cell under it; cells outside the
//    map count as never observed), and the centre must not be in an inscribed/lethal cell.
#pragma once

#include <limits>
#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/common/swept_circle.hpp"
#include "nav/common/pose2d.hpp"
#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/obstacle.hpp"

namespace bipednav::planning {

/// Clearance (m) of point p at band time t to all obstacles (moving ones only while
/// t <= dynamic_horizon); +inf without obstacles.
double PointClearance(const Eigen::Vector2d& p, double t, const ObstacleList& obstacles,
                      double dynamic_horizon = std::numeric_limits<double>::infinity());

/// Minimum clearance over points sampled every `step` metres along the band, skipping the start.
double BandClearance(const Band& band, const ObstacleList& obstacles, double step,
                     double dynamic_horizon = std::numeric_limits<double>::infinity());

/// Whether the band keeps min(footprint_radius, start clearance, end clearance) everywhere
/// (moving obstacles up to dynamic_horizon seconds of band time).
bool BandCollisionFree(const Band& band, const ObstacleList& obstacles, double footprint_radius,
                       double dynamic_horizon = std::numeric_limits<double>::infinity());

/// Whether a footprint circle centred at (x, y) is free in the grid: CircleFree (swept_circle.hpp)
/// and the centre cell, when in the map, neither inscribed nor lethal.
bool FootprintFree(const CostGrid& grid, double x, double y, double footprint_radius);

/// Index of the first of poses 1 … num_poses (and points between) whose footprint is not free,
/// or −1 if all are free. When the start itself is not free (the robot already stands too close)
/// the check passes (−1): only the obstacle-list check, which lets the robot back off, applies.
int FirstCostmapCollision(const CostGrid& grid, const Band& band, int num_poses,
                          double footprint_radius);

}  // namespace bipednav::planning
