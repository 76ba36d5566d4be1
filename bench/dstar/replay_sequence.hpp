// Replayable sequences of robot moves and map changes for the D* Lite benchmarks. Maps are drawn
// from disc obstacles with costmap_2d-style inflation (lethal inside the disc, inscribed within
// inscribed_radius, then 252 * exp(-cost_scaling_factor * (d - inscribed_radius)) up to
// inflation_radius); each step lists exactly the cells whose cost changed.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "nav/common/cost_grid.hpp"

namespace bipednav::bench {

struct ReplayStep {
  double start_x = 0.0, start_y = 0.0;                      // robot position before planning, m
  std::vector<std::pair<Cell, std::uint8_t>> changes;       // cell, new cost
};

struct ReplaySequence {
  std::string name;
  CostGrid initial;
  double start_x = 0.0, start_y = 0.0, goal_x = 0.0, goal_y = 0.0;
  std::vector<ReplayStep> steps;
  std::size_t changed_steps = 0;  // steps with at least one changed cell
};

/// Random map of size x size cells (0.1 m) with disc obstacles (r 0.1-0.5 m, one per ~4 m^2);
/// each step the robot advances `advance` cells along its path and either (1 in 4) a previously
/// added obstacle vanishes or a small one (r = 0.1 m, ~150 changed cells with inflation) appears:
/// with probability on_path_fraction on the path 1-2 m ahead, otherwise 1-3 m from the robot in
/// a random direction.
ReplaySequence MakeRandomSequence(int size, int steps, int advance, double on_path_fraction, std::uint64_t seed);

/// Paper sim 1 style: 6 m x 6 m at 0.1 m (60 x 60), nine cylinders r = 0.15 m on a 1.5 m lattice,
/// unknown (free) at start; the robot moves 1 cell per replan from (0.5, 0.5) towards (5.5, 5.5)
/// and each cylinder enters the map when it comes within sensor_range of the robot.
ReplaySequence MakeCylinderSequence(double sensor_range);

}  // namespace bipednav::bench
