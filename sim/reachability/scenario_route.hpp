// A scenario's route on its ground-truth occupancy (clearance_field.hpp): from the robot's start
// through every goal in order, for the robot's footprint disc (kRobotFootprintRadius, 0.3 m).
// Scenario generators assert with it that a world is feasible; sweeps take the optimal route
// length from it for the BARN-style score (optimal time = length / max_vel_x).
// With several goals the legs are summed in order (start -> goals[0] -> goals[1] ...), which is
// an upper bound of the shortest route when a goal is preempted before it is reached.
#pragma once

#include <vector>

#include "nav/common/result.hpp"
#include "sim/reachability/route_search.hpp"
#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

struct ScenarioRoute {
  std::vector<Route> legs;  // legs[0]: start -> goals[0]; legs[k]: goals[k-1] -> goals[k]
  double length_m = 0.0;    // sum of the legs
};

/// The route, or an error naming the leg that has none ("from the start [x, y] to goals[0]...").
Result<ScenarioRoute> FindScenarioRoute(const Scenario& scenario, const RouteSearchConfig& config = {});

}  // namespace bipednav::sim
