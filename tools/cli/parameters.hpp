// The run's tunable parameters by name: what a scenario's `nav:` and `sensors:` sections may
// override (docs/scenario-format.md) and what `bipednav config` prints. Names follow
// teb_local_planner and costmap_2d where a counterpart exists. Every entry binds a YAML key to one field of RunOptions,
// with its unit and meaning; unknown keys, wrong types (read by the strict readers of
// sim/input/yaml_reader.hpp, tags included) and values out of range are errors naming the key and
// the line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/input/yaml_reader.hpp"
#include "sim/run/run_options.hpp"

namespace bipednav::cli {

/// Applies a scenario's `nav:` and `sensors:` maps onto `options`. `source` names the file in
/// error messages, e.g. "x.yaml:7: nav.max_vel_x: expected a number, got 'fast'" (all problems,
/// one per line). The nodes keep the marks of the file they were loaded from.
Result<bool> ApplyParameterOverrides(const YAML::Node& nav, const YAML::Node& sensors, const std::string& source,
                                     sim::RunOptions& options);

/// Applies one parameter by its full key ("nav.max_vel_x", "sensors.depth.width"), the value read
/// by the same strict readers as a scenario's sections; problems go to `diag` at the value's path
/// and line ("m.yaml:7: parameters.nav.max_vel_x[1]: must be in [0.01, 2], got 9"). How sweep
/// manifests check their parameter grid.
void ApplyParameter(const std::string& key, const sim::yaml::Field& value, sim::yaml::Diagnostics& diag,
                    sim::RunOptions& options);

/// Applies `run --set KEY=VALUE` items in order (after the scenario's sections: the command line
/// wins). VALUE is one YAML scalar, loaded under the scenario file's limits (bounded_yaml.hpp) and
/// read like the same key in a scenario; all problems, one per line, e.g.
/// "--set: nav.max_vel_x: expected a number, got 'fast'".
Result<bool> ApplySetOptions(const std::vector<std::string>& sets, sim::RunOptions& options);

/// The effective parameters as YAML (sections nav and sensors), with units as comments.
std::string FormatParameters(const sim::RunOptions& options);

}  // namespace bipednav::cli
