// The run's tunable parameters by name: what a scenario's `nav:` and `sensors:` sections may
// override (DESIGN.md §3.1) and what `bipednav config` prints. Names follow teb_local_planner and
// costmap_2d where a counterpart exists. Every entry binds a YAML key to one field of RunOptions,
// with its unit and meaning; unknown keys and wrong types are errors naming the key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "nav/common/result.hpp"
#include "sim/run/run_options.hpp"

namespace bipednav::cli {

/// Applies a scenario's `nav:` and `sensors:` maps onto `options`. `source` names the file in
/// error messages, e.g. "x.yaml: nav.max_vel_x: expected a number, got 'fast'".
Result<bool> ApplyParameterOverrides(const YAML::Node& nav, const YAML::Node& sensors, const std::string& source,
                                     sim::RunOptions& options);

/// Applies one parameter by its full key ("nav.max_vel_x", "sensors.depth.width") with a YAML
/// value (a scalar); the error says what is wrong without naming a file ("unknown parameter ...",
/// "expected a number, got 'fast'"). How `run --set` and sweep manifests set parameters.
Result<bool> ApplyParameter(const std::string& key, const YAML::Node& value, sim::RunOptions& options);

/// The effective parameters as YAML (sections nav and sensors), with units as comments.
std::string FormatParameters(const sim::RunOptions& options);

}  // namespace bipednav::cli
