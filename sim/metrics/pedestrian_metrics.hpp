// The metrics' `pedestrians` object (README "Metrics"): how close the robot came to people and
// how long it stood. Computed by sim/safety/social_metrics.hpp, which defines each quantity.
// Units: metres, seconds; +inf (written as null) when there was nothing to measure.
#pragma once

#include <limits>

namespace bipednav::sim {

struct PedestrianMetrics {
  int count = 0;  // pedestrians (moving obstacles) in the scenario
  double min_distance_m = std::numeric_limits<double>::infinity();
  double min_time_to_collision_s = std::numeric_limits<double>::infinity();
  double time_in_intimate_space_s = 0.0;  // nearest pedestrian closer than 0.45 m
  double time_in_personal_space_s = 0.0;  // nearest pedestrian closer than 1.2 m
  double time_stopped_s = 0.0;            // robot slower than 0.05 m/s
};

}  // namespace bipednav::sim
