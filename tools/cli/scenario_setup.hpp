// The one validation path of a scenario file. `bipednav check`, `config` and `run` all read a
// scenario through ValidateScenario()/LoadScenarioSetup(), and check builds the run exactly as run
// does (world, sensors, navigator: every factory validates its part), so a file check accepts is a
// file run accepts with the default command line.
#pragma once

#include <memory>
#include <string>

#include "nav/common/result.hpp"
#include "sim/run/scenario_runner.hpp"

namespace bipednav::cli {

/// The robot model (MJCF, for the simulator) and description (URDF, for the navigator).
struct ModelPaths {
  std::string mjcf;
  std::string urdf;
};
/// The given files; an empty one is taken from the data folder (models/digit.xml,
/// models/digit.urdf; data_dir.hpp), which must then be found.
Result<ModelPaths> ResolveModelPaths(const std::string& mjcf, const std::string& urdf);

/// A scenario with the run options it implies.
struct ScenarioSetup {
  sim::Scenario scenario;
  /// Defaults with the scenario's nav: and sensors: overrides, the robot description's footprint
  /// and base height, and the robot model.
  sim::RunOptions options;
};

/// Reads the scenario strictly (sim/scenario/scenario_loader.hpp), applies its overrides
/// (tools/cli/parameters.hpp) and the robot description. Errors as `FILE:LINE: KEY: what`.
Result<ScenarioSetup> LoadScenarioSetup(const std::string& path, const ModelPaths& models);

/// Builds the run: the MuJoCo world with the robot and sensors, and the navigator. Errors name the
/// scenario file.
Result<std::unique_ptr<sim::ScenarioRunner>> BuildRunner(const ScenarioSetup& setup,
                                                         std::unique_ptr<sim::WalkingController> controller);

/// The stand-in walker at the scenario's start.
Result<std::unique_ptr<sim::WalkingController>> MakeStandIn(const ScenarioSetup& setup);

/// BuildRunner() with the stand-in walker, discarded: everything run validates before its first
/// step (run does this before it connects to a real robot).
Result<bool> ValidateRun(const ScenarioSetup& setup);

/// LoadScenarioSetup() with the data folder's robot files, then ValidateRun(): what check and
/// config do.
Result<ScenarioSetup> ValidateScenario(const std::string& path);

}  // namespace bipednav::cli
