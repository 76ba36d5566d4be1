// The run's tunable parameters by name: what a scenario's `nav:` and `sensors:` sections may
// override (docs/scenario-format.md) and what `bipednav config` prints. Names follow
// teb_local_planner and costmap_2d where a counterpart exists. Every entry binds a YAML key to one field of RunOptions,
// with its unit and meaning; unknown keys, wrong types (read by the strict readers of
// sim/input/yaml_reader.hpp, tags included) and values out of range are errors naming the key and
// the line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "nav/common/result.hpp"
#include "sim/run/run_options.hpp"

namespace bipednav::cli {

/// Applies a scenario's `nav:` and `sensors:` maps onto `options`. `source` names the file in
/// error messages, e.g. "x.yaml:7: nav.max_vel_x: expected a number, got 'fast'" (all problems,
/// one per line). The nodes keep the marks of the file they were loaded from.
Result<bool> ApplyParameterOverrides(const YAML::Node& nav, const YAML::Node& sensors, const std::string& source,
                                     sim::RunOptions& options);

/// The effective parameters as YAML (sections nav and sensors), with units as comments.
std::string FormatParameters(const sim::RunOptions& options);

}  // namespace bipednav::cli
