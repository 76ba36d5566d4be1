// `bipednav generate`: one procedural world of a family (world_family.hpp) as scenario file text,
// valid for `bipednav check` and feasible by construction. A world is drawn, written, read back
// with the strict loader (ParseScenario) and searched for a route for the robot's footprint
// (radius kRobotFootprintRadius) from its start through every goal on the ground-truth occupancy
// (sim/reachability: walls, static obstacles, people where they stop for good); a draw that fails
// either test is discarded and the next random stream drawn, up to kMaxAttempts.
//
// Same request, same bytes: world i of (family, difficulty, seed) comes from its own random
// stream (SplitMix64 of the four and the attempt number), so it does not depend on how many
// worlds are generated with it. Duration: 10 s + 2.5 x the route at 0.5 m/s (the default
// nav.max_vel_x), plus 10 s with pedestrians, rounded up to 5 s.
#pragma once

#include <cstdint>
#include <string>

#include "nav/common/result.hpp"
#include "sim/worldgen/world_family.hpp"

namespace bipednav::sim {

struct GenerateRequest {
  WorldFamily family = WorldFamily::kForest;
  int difficulty_pct = 50;  // difficulty in hundredths, [0, 100]
  std::uint64_t seed = 0;
  int index = 0;            // world number, >= 0
};

struct GeneratedWorld {
  std::string name;               // e.g. "forest_d050_s1_003" (the file is name + ".yaml")
  std::string yaml;               // the scenario file's text
  double route_length_m = 0.0;    // the route found on the ground-truth occupancy
  double duration_s = 0.0;
  std::string summary;            // what was drawn, one line
  int attempts = 0;               // draws it took
};

inline constexpr int kMaxAttempts = 200;

/// The world's name: FAMILY_dDDD_sSEED_III (DDD: difficulty in hundredths, III: index).
std::string WorldName(const GenerateRequest& request);

/// A difficulty in [0, 1] in steps of 0.01 as hundredths; an error says what is wrong.
Result<int> DifficultyPercent(double difficulty);

/// The world, or an error when no draw passed both tests in kMaxAttempts (a generator defect).
Result<GeneratedWorld> GenerateWorld(const GenerateRequest& request);

}  // namespace bipednav::sim
