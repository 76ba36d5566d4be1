// A short human-readable summary of a validated scenario, as `bipednav check` prints it.
#pragma once

#include <string>

#include "sim/scenario/scenario.hpp"

namespace bipednav::cli {

/// Multi-line summary (each line ends in '\n'): name, duration, seed, controller, walls, static
/// and dynamic obstacle counts (one line per dynamic obstacle), start pose, goals with times,
/// success tolerances. Units: m, s, rad.
std::string FormatScenarioSummary(const sim::Scenario& scenario);

}  // namespace bipednav::cli
