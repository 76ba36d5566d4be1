// Internal to sim/scenario: the structural reader (YAML -> Scenario) and the geometric checks
// that run on a structurally valid Scenario. Use scenario_loader.hpp instead.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <vector>

#include "sim/scenario/scenario.hpp"
#include "sim/input/yaml_reader.hpp"

namespace bipednav::sim::detail {

/// 1-based lines of the values the geometric checks talk about (0 = unknown).
struct SourceLines {
  int walls = 0;
  int start = 0;
  std::vector<int> goal_poses;  // one per goal
};

/// Reads every key of the file; problems go to `diag`. The result is meaningful only when
/// `diag` stays empty.
Scenario ReadScenario(const YAML::Node& root, yaml::Diagnostics& diag, SourceLines& lines);

/// Reads `world` (walls and obstacles) into `scenario`.
void ReadWorld(const yaml::Field& field, yaml::Diagnostics& diag, Scenario& scenario,
               SourceLines& lines);

/// Footprint, wall and goal-timing checks on a structurally valid scenario.
void CheckScenario(const Scenario& scenario, const SourceLines& lines, yaml::Diagnostics& diag);

}  // namespace bipednav::sim::detail
