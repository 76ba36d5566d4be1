// Removes tracked movers from a copy of the local costmap, so that the local planner sees each
// pedestrian once, as a moving obstacle predicted along the band's time axis, and not also as the
// lethal cells where the sensors last saw it (which freeze it where it is now: a band then may
// not cross a lane the pedestrian is just leaving, and the executive's recovery backs off).
// A mover clears the lethal and inscribed cells whose centre lies within radius + margin of the
// segment from position − velocity · trail to position (the map lags the mover by up to its
// clearing delay). Frame: that of the grid and the movers (odometry). Cells become kFree.
#pragma once

#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/common/result.hpp"
#include "nav/planning/passing/passing_decision.hpp"

namespace bipednav::nav {

struct MoverMaskConfig {
  double margin = 0.15;  // m beyond the mover's radius
  double trail = 0.5;    // s of the mover's past track cleared too
};

/// Ok, or an error naming the first bad field.
Result<void> Validate(const MoverMaskConfig& config);

/// `grid` with the movers' cells cleared (see the header comment).
void ClearMovers(CostGrid& grid, const std::vector<planning::Mover>& movers, const MoverMaskConfig& config);

/// `grid` with a pacer's whole track cleared (bounded_crossing.hpp): the lethal cells whose centre
/// lies within `radius` + margin of the line through a and b, and the inscribed cells within
/// `radius` + margin + `footprint` (the footprint's radius: the halo the inflation put around
/// those marks, whose centre cells the local planner's feasibility check refuses), whose
/// projection onto it lies within `radius` beyond a or b. The sensors leave marks where a pacer
/// stood to turn by a wall, which stay until something sees through them and block the lane
/// beside that wall; the crossing predicts the pacer over all of its track. Flat ends: a and b
/// lie the pacer's radius and half a cell short of the walls, whose marks are kept (the footprint
/// check still meets them: clearing their inscribed cells lets nothing through).
void ClearTrack(CostGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius, double footprint,
                const MoverMaskConfig& config);

}  // namespace bipednav::nav
