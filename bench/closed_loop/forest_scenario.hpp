// Generated forests for the scale series of the closed-loop benchmark: the same 12 m walk from
// (0, 0) to (12, 0) through `count` cylinders (trunks: radius 0.10-0.25 m, height 1.5-3 m) placed
// uniformly at random in the 60 m x 60 m square centred on the walk, outside a 3 m wide corridor
// around it (|y| < 1.5 m for -2 <= x <= 14), so every forest leaves the same path free. The
// trees come from one seeded sequence: the forest of n trees is the first n of the forest of m >
// n, so the series only adds trees. No walls. Same count and seed, same text.
#pragma once

#include <cstdint>
#include <string>

namespace bipednav::bench {

/// Scenario YAML of the forest (count >= 1, duration `duration_s`, ground-truth localisation).
std::string ForestScenarioYaml(int count, std::uint64_t seed, double duration_s);

}  // namespace bipednav::bench
