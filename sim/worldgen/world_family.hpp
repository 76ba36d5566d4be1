// The procedural scenario families of `bipednav generate` and what a family draws. Each family is
// one source file (family_*.cpp) with one function that draws a candidate world from a
// difficulty in [0, 1] and a random stream; generator.hpp checks it (valid scenario file, a route
// for the robot's footprint on the ground-truth occupancy) and draws again when it fails.
// Units: metres, seconds, radians; world frame x forward, y left.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/worldgen/generator_rng.hpp"

namespace bipednav::sim {

enum class WorldFamily { kForest, kRooms, kPedestrians, kOpen };

const char* ToString(WorldFamily family);
/// "forest", "rooms", "pedestrians" or "open"; an error lists them.
Result<WorldFamily> ParseWorldFamily(const std::string& name);
/// Every family, in the order above.
const std::vector<WorldFamily>& AllWorldFamilies();

/// A candidate world: the scenario without name, seed and duration (the generator sets them), and
/// one line saying what was drawn ("14 obstacles, minimum gap 0.83 m").
struct DrawnWorld {
  Scenario scenario;
  std::string summary;
};

/// What a family's draw gets: the difficulty in [0, 1] and the world's index (pedestrian
/// archetypes cycle with it).
struct DrawInput {
  double difficulty = 0.5;
  int index = 0;
};

/// A draw returns nothing when the attempt cannot be completed (e.g. no room for an obstacle
/// after many tries); the generator then draws again with the next random stream.
std::optional<DrawnWorld> DrawForest(const DrawInput& in, GeneratorRng& rng);
std::optional<DrawnWorld> DrawRooms(const DrawInput& in, GeneratorRng& rng);
std::optional<DrawnWorld> DrawPedestrians(const DrawInput& in, GeneratorRng& rng);
std::optional<DrawnWorld> DrawOpen(const DrawInput& in, GeneratorRng& rng);

}  // namespace bipednav::sim
