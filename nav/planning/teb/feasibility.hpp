// Collision checks of a band, used to decide whether a trajectory may be executed.
//  - Against the obstacle list: the clearance (distance from the robot centre to the obstacle
//    surface, moving obstacles at their predicted position at that band time) sampled along
//    every segment; the band is collision-free when it never gets closer than
//    min(footprint_radius, clearance at the start) — so a robot already too close may back off.
//  - Against the local costmap (teb_local_planner's feasibility_check_no_poses): the footprint
//    circle of the first poses (and points between them) must not touch a lethal cell, and the
//    centre must not be in an inscribed/lethal cell. Cells outside the map count as free.
#pragma once

#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/common/pose2d.hpp"
#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/obstacle.hpp"

namespace bipednav::planning {

/// Clearance (m) of point p at band time t to all obstacles; +inf without obstacles.
double PointClearance(const Eigen::Vector2d& p, double t, const ObstacleList& obstacles);

/// Minimum clearance over points sampled every `step` metres along the band, skipping the start.
double BandClearance(const Band& band, const ObstacleList& obstacles, double step);

/// Whether the band keeps min(footprint_radius, start clearance) everywhere.
bool BandCollisionFree(const Band& band, const ObstacleList& obstacles, double footprint_radius);

/// Whether a footprint circle centred at (x, y) is free in the grid.
bool FootprintFree(const CostGrid& grid, double x, double y, double footprint_radius);

/// Index of the first of poses 1 … num_poses (and points between) whose footprint is not free,
/// or −1 if all are free. When the start itself is not free (the robot already stands too close)
/// the check passes (−1): only the obstacle-list check, which lets the robot back off, applies.
int FirstCostmapCollision(const CostGrid& grid, const Band& band, int num_poses,
                          double footprint_radius);

}  // namespace bipednav::planning
