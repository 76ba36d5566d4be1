// The navigator's tunable parameters, each defined once (nav/common/parameter_table.hpp): key
// under `nav.` (teb_local_planner / costmap_2d names where they have a counterpart), unit,
// meaning, range and the NavigatorConfig field it sets; the default is NavigatorConfig's.
// tools/cli/parameters.cpp reads scenario files and `--set` through this table, and
// Navigator::Create checks every value against it (docs/scenario-format.md, `bipednav config`).
#pragma once

#include <vector>

#include "nav/common/parameter_table.hpp"
#include "nav/navigator/navigator_config.hpp"

namespace bipednav::nav {

/// In the order `bipednav config` prints them (parameters of one sub-section together).
const std::vector<Parameter<NavigatorConfig>>& NavigatorParameters();

/// Every tunable value of `config` within its table range ("nav.max_vel_x must be in ...").
Result<void> ValidateParameters(const NavigatorConfig& config);

}  // namespace bipednav::nav
