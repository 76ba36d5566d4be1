// Scenario -> YAML text in the scenario file form (docs/scenario-format.md), byte for byte the same for
// the same scenario: numbers in fixed notation rounded to millimetres / milliseconds /
// milliradians (3 decimals, trailing zeros dropped, no "-0"), keys in a fixed order, one obstacle
// per line (flow style) except dynamic ones (block style with their motion on one line).
// Written: name, description, seed, duration, world (walls, obstacles), robot.start, goals, and
// success only when it differs from the defaults. `nav` and `sensors` overrides are not written.
#pragma once

#include <string>

#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

/// The file text; `header` (may be empty) is written first as '#' comment lines.
std::string WriteScenarioYaml(const Scenario& scenario, const std::string& header);

/// A number as the writer prints it: fixed, 3 decimals, trailing zeros dropped ("1.25", "-0.5", "3").
std::string FormatFixed3(double value);

}  // namespace bipednav::sim
