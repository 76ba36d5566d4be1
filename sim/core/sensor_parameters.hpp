// The sensor suite's tunable parameters, each defined once (nav/common/parameter_table.hpp): key
// under `sensors.`, unit, meaning, range and the SensorSuiteConfig field it sets; the default is
// SensorSuiteConfig's. One `depth.*` value sets both D430s. tools/cli/parameters.cpp reads
// scenario files and `--set` through this table, and Simulation::Create checks every value
// against it (docs/scenario-format.md, `bipednav config`).
#pragma once

#include <vector>

#include "nav/common/parameter_table.hpp"
#include "sim/core/simulation.hpp"

namespace bipednav::sim {

/// In the order `bipednav config` prints them.
const std::vector<Parameter<SensorSuiteConfig>>& SensorParameters();

/// Every tunable value of `config` within its table range ("sensors.lidar.rate_hz must be ...").
Result<void> ValidateParameters(const SensorSuiteConfig& config);

}  // namespace bipednav::sim
