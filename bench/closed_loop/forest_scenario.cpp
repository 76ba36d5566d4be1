#include "bench/closed_loop/forest_scenario.hpp"

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

namespace bipednav::bench {

std::string ForestScenarioYaml(int count, std::uint64_t seed, double duration_s) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-24.0, 36.0), y(-30.0, 30.0), radius(0.10, 0.25), height(1.5, 3.0);
  std::ostringstream s;
  s << std::setprecision(6);
  s << "name: forest_" << count << "\n"
    << "description: generated forest of " << count << " trees around a 12 m walk (closed_loop_bench)\n"
    << "seed: " << seed << "\n"
    << "duration: " << duration_s << "\n"
    << "world:\n  obstacles:\n";
  for (int placed = 0; placed < count;) {
    const double cx = x(rng), cy = y(rng), r = radius(rng), h = height(rng);
    if (cx > -2.0 - r && cx < 14.0 + r && std::abs(cy) < 1.5 + r) continue;  // keep the corridor free
    s << "    - {shape: cylinder, xy: [" << cx << ", " << cy << "], radius: " << r << ", height: " << h << "}\n";
    ++placed;
  }
  s << "robot: {start: [0.0, 0.0, 0.0]}\n"
    << "goals: [{time: 0, pose: [12.0, 0.0, 0.0]}]\n"
    << "nav: {localization: ground_truth}\n";
  return s.str();
}

}  // namespace bipednav::bench
