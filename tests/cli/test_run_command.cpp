// `bipednav run` on bad input and failing runs (DESIGN.md §3.2): a missing or malformed file or a
// goal inside an obstacle exits 2 naming the problem; an unreachable goal and a timeout end as a
// clean failure (exit 1) with the metrics file still written and valid.
#include <nlohmann/json.hpp>

#include "tests/cli/run_bipednav.hpp"

namespace bipednav {
namespace {

std::string WriteScenario(const std::string& name, const std::string& yaml) {
  const std::string path = ::testing::TempDir() + "/" + name + "_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << yaml;
  return path;
}

nlohmann::json ReadMetrics(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

TEST(RunCommand, MissingFileIsBadInput) {
  const Outcome o = RunBipednav("run /nonexistent/scenario.yaml");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_TRUE(Contains(o.err, "/nonexistent/scenario.yaml")) << o.err;
}

TEST(RunCommand, MalformedScenarioIsBadInputNamingTheKey) {
  const std::string path = WriteScenario("bad_radius", R"(
name: bad_radius
duration: 10
world: {obstacles: [{shape: cylinder, xy: [1, 1], radius: -0.2, height: 1}]}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [3, 0, 0]}]
)");
  const Outcome o = RunBipednav("run '" + path + "'");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_TRUE(Contains(o.err, "world.obstacles[0].radius")) << o.err;
}

TEST(RunCommand, GoalInsideAnObstacleIsBadInput) {
  const std::string path = WriteScenario("goal_in_box", R"(
name: goal_in_box
duration: 10
world: {obstacles: [{shape: box, xy: [3, 0], size: [1, 1], height: 1}]}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [3, 0, 0]}]
)");
  const Outcome o = RunBipednav("run '" + path + "'");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_TRUE(Contains(o.err, "goals[0]")) << o.err;
}

TEST(RunCommand, UnknownOptionAndBadValuesAreUsageErrors) {
  EXPECT_EQ(RunBipednav("run " + Scenario("paper_sim_static.yaml") + " --no-such-option").exit_code, 2);
  const Outcome o = RunBipednav("run " + Scenario("paper_sim_static.yaml") + " --localization gps");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_TRUE(Contains(o.err, "gps")) << o.err;
}

TEST(RunCommand, UnreachableGoalFailsCleanlyAndStillWritesMetrics) {
  // The goal sits in a closed box of walls the robot cannot enter.
  const std::string path = WriteScenario("sealed_goal", R"(
name: sealed_goal
duration: 40
world:
  walls: [[-1, -2], [6, 2]]
  obstacles:
    - {shape: box, xy: [4.0, 1.0], size: [2.0, 0.2], height: 1.2}
    - {shape: box, xy: [4.0, -1.0], size: [2.0, 0.2], height: 1.2}
    - {shape: box, xy: [3.0, 0.0], size: [0.2, 2.2], height: 1.2}
    - {shape: box, xy: [5.0, 0.0], size: [0.2, 2.2], height: 1.2}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [4.0, 0.0, 0.0]}]
)");
  const std::string metrics = ::testing::TempDir() + "/sealed_" + std::to_string(getpid()) + ".json";
  const Outcome o = RunBipednav("run '" + path + "' --metrics '" + metrics + "' --localization ground_truth");
  EXPECT_EQ(o.exit_code, 1) << o.err;
  const nlohmann::json m = ReadMetrics(metrics);
  ASSERT_FALSE(m.is_discarded());
  EXPECT_EQ(m["success"], false);
  EXPECT_NE(m["outcome"], "succeeded");
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["scenario"], "sealed_goal");
}

}  // namespace
}  // namespace bipednav

namespace bipednav {
namespace {

TEST(ConfigCommand, PrintsDefaultsAndAppliesScenarioOverrides) {
  const Outcome d = RunBipednav("config");
  EXPECT_EQ(d.exit_code, 0);
  EXPECT_TRUE(Contains(d.out, "max_vel_x: 0.5")) << d.out;
  EXPECT_TRUE(Contains(d.out, "azimuth_resolution_deg: 0.2")) << d.out;
  const std::string path = WriteScenario("overrides", R"(
name: overrides
duration: 10
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [2, 0, 0]}]
nav: {max_vel_x: 0.3, enable_homotopy_class_planning: false}
sensors: {lidar: {rate_hz: 5}, depth: {width: 212, height: 120}}
)");
  const Outcome o = RunBipednav("config '" + path + "'");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(Contains(o.out, "max_vel_x: 0.3")) << o.out;
  EXPECT_TRUE(Contains(o.out, "enable_homotopy_class_planning: false")) << o.out;
  EXPECT_TRUE(Contains(o.out, "rate_hz: 5")) << o.out;
  EXPECT_TRUE(Contains(o.out, "width: 212")) << o.out;
}

TEST(ConfigCommand, UnknownOrMistypedOverridesAreBadInputNamingTheKey) {
  const std::string path = WriteScenario("bad_overrides", R"(
name: bad_overrides
duration: 10
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [2, 0, 0]}]
nav:
  max_vel_x: fast
  no_such_parameter: 1
sensors:
  lidar: {rate_hz: -3}
)");
  for (const char* cmd : {"config", "run"}) {
    const Outcome o = RunBipednav(std::string(cmd) + " '" + path + "'");
    EXPECT_EQ(o.exit_code, 2) << cmd;
    EXPECT_TRUE(Contains(o.err, "nav.max_vel_x")) << o.err;
    EXPECT_TRUE(Contains(o.err, "nav.no_such_parameter")) << o.err;
    EXPECT_TRUE(Contains(o.err, "sensors.lidar.rate_hz")) << o.err;
  }
}

}  // namespace
}  // namespace bipednav
