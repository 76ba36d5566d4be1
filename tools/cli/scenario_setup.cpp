#include "tools/cli/scenario_setup.hpp"

#include "sim/robot/urdf_robot_description.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/walker/standin_walker.hpp"
#include "tools/cli/data_dir.hpp"
#include "tools/cli/parameters.hpp"

namespace bipednav::cli {

Result<ModelPaths> ResolveModelPaths(const std::string& mjcf, const std::string& urdf) {
  ModelPaths paths{mjcf, urdf};
  if (!paths.mjcf.empty() && !paths.urdf.empty()) return paths;
  auto data = FindDataDir(ThisProcessDataDirInputs());
  if (!data) return MakeError(data.error());
  if (paths.mjcf.empty()) paths.mjcf = (data->Models() / "digit.xml").string();
  if (paths.urdf.empty()) paths.urdf = (data->Models() / "digit.urdf").string();
  return paths;
}

Result<ScenarioSetup> LoadScenarioSetup(const std::string& path, const ModelPaths& models) {
  auto scenario = sim::LoadScenario(path);
  if (!scenario) return MakeError(scenario.error());
  ScenarioSetup setup{std::move(*scenario), sim::RunOptions{}};
  auto overrides = ApplyParameterOverrides(setup.scenario.nav, setup.scenario.sensors, setup.scenario.source,
                                           setup.options);
  if (!overrides) return MakeError(overrides.error());
  // The navigation side's robot description comes from the URDF (its footprint).
  auto robot = sim::LoadRobotDescription(models.urdf);
  if (!robot) return MakeError(robot.error());
  setup.options.nav = setup.options.nav.WithFootprintRadius(robot->footprint_radius);
  setup.options.simulation.robot_mjcf = models.mjcf;
  return setup;
}

Result<std::unique_ptr<sim::WalkingController>> MakeStandIn(const ScenarioSetup& setup) {
  auto walker = sim::StandInWalker::Create(setup.options.walker, setup.scenario.robot.start, 0.0);
  if (!walker) return MakeError(setup.scenario.source + ": " + walker.error());
  return std::unique_ptr<sim::WalkingController>(std::make_unique<sim::StandInWalker>(std::move(*walker)));
}

Result<std::unique_ptr<sim::ScenarioRunner>> BuildRunner(const ScenarioSetup& setup,
                                                         std::unique_ptr<sim::WalkingController> controller) {
  auto runner = sim::ScenarioRunner::Create(setup.scenario, setup.options, std::move(controller));
  if (!runner) return MakeError(setup.scenario.source + ": " + runner.error());
  return runner;
}

Result<bool> ValidateRun(const ScenarioSetup& setup) {
  auto walker = MakeStandIn(setup);
  if (!walker) return MakeError(walker.error());
  auto runner = BuildRunner(setup, std::move(*walker));
  if (!runner) return MakeError(runner.error());
  return true;
}

Result<ScenarioSetup> ValidateScenario(const std::string& path) {
  auto models = ResolveModelPaths("", "");
  if (!models) return MakeError(models.error());
  auto setup = LoadScenarioSetup(path, *models);
  if (!setup) return setup;
  auto valid = ValidateRun(*setup);
  if (!valid) return MakeError(valid.error());
  return setup;
}

}  // namespace bipednav::cli
