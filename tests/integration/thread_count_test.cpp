// One thread or two, the same run: paper sim 2 (LOAM localisation, both depth cameras, the
// LiDAR, pedestrians) closed-loop for 12 s of sim time with the sensor simulation's and LOAM's
// thread count (sensors.ray_threads: also TEB's) at 1 and at 2; every metric but the wall-clock
// ones must be identical to the last digit (the threads split rows, columns, rings, points and
// TEB's alternatives, each computed on its own and gathered in order). The same for the pipelined
// order (the navigator's step beside the next sim step), which is a run of its own.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "sim/metrics/run_metrics.hpp"
#include "sim/robot/urdf_robot_description.hpp"
#include "sim/run/scenario_runner.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/walker/standin_walker.hpp"
#include "tools/cli/parameters.hpp"

namespace bipednav {
namespace {

nlohmann::json RunWithThreads(int threads, bool pipelined = false) {
  auto scenario = sim::LoadScenario(std::string(BIPEDNAV_SOURCE_DIR) + "/scenarios/paper_sim_dynamic.yaml");
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  scenario->duration = 12.0;
  sim::RunOptions options;
  EXPECT_TRUE(cli::ApplyParameterOverrides(scenario->nav, scenario->sensors, scenario->source, options).ok());
  options.simulation.sensors.ray_threads = threads;
  options.pipelined = pipelined;
  const auto robot = sim::LoadRobotDescription(std::string(BIPEDNAV_SOURCE_DIR) + "/models/digit.urdf");
  EXPECT_TRUE(robot.ok());
  options.nav = options.nav.WithFootprintRadius(robot->footprint_radius);
  auto walker = sim::StandInWalker::Create(options.walker, scenario->robot.start, 0.0);
  EXPECT_TRUE(walker.ok());
  auto runner = sim::ScenarioRunner::Create(*scenario, options, std::make_unique<sim::StandInWalker>(std::move(*walker)));
  EXPECT_TRUE(runner.ok()) << runner.error();
  nlohmann::json j = nlohmann::json::parse(sim::ToJson((*runner)->Run()));
  for (const char* wall : {"wall_time_s", "real_time_factor", "timing_ms"}) j.erase(wall);
  return j;
}

TEST(ThreadCount, OneAndTwoThreadsGiveIdenticalMetrics) {
  const nlohmann::json one = RunWithThreads(1), two = RunWithThreads(2);
  EXPECT_GT(one.at("path_length_m").get<double>(), 1.0);  // the robot walked (1.7 m)
  EXPECT_EQ(one.dump(), two.dump());
}

TEST(ThreadCount, PipelinedOneAndTwoThreadsGiveIdenticalMetrics) {
  const nlohmann::json one = RunWithThreads(1, true), two = RunWithThreads(2, true);
  EXPECT_GT(one.at("path_length_m").get<double>(), 1.0);
  EXPECT_EQ(one.dump(), two.dump());
  // The command takes effect a step later: not the default order's run.
  EXPECT_NE(one.dump(), RunWithThreads(1).dump());
}

}  // namespace
}  // namespace bipednav
