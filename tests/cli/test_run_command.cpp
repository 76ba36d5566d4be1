// `bipednav run` on bad input and failing runs (docs/cli.md): a missing or malformed file or a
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

namespace bipednav {
namespace {

/// The first line of a message.
std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

TEST(OneValidationPath, CheckConfigAndRunRefuseTheSameOverridesNamingKeyAndLine) {
  const std::string head = "name: overrides\nduration: 10\nrobot: {start: [0, 0, 0]}\ngoals: [{time: 0, pose: [2, 0, 0]}]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"nav: {max_vel_x: !!str 0.3}", ":5: nav.max_vel_x: expected a number, got '0.3' tagged !!str"},
      {"nav: {max_vel_x: \"0.3\"}", ":5: nav.max_vel_x: expected a number, got the string '0.3'"},
      {"nav: {max_vel_x: 7}", ":5: nav.max_vel_x: must be in [0.01, 2], got 7"},
      {"nav: {max_number_classes: 0x3}", ":5: nav.max_number_classes: expected an integer, got '0x3'"},
      {"nav: {use_lidar: \"yes\"}", ":5: nav.use_lidar: expected true or false, got the string 'yes'"},
      {"nav:\n  max_vel_x: 0.3\n  ? [a, b]\n  : 3", ":7: nav: keys must be plain names, got a list"},
      {"nav: {teb: {max_vel_x: 0.3}}", ":5: nav.teb: unknown parameter"},
      {"sensors: {lidar: 5}", ":5: sensors.lidar: expected a map of parameters, got '5'"},
      {"sensors: {depth: {width: 64.5}}", ":5: sensors.depth.width: expected an integer, got '64.5'"},
      {"nav: {localization: gps}", ":5: nav.localization: must be one of loam | ground_truth, got 'gps'"},
      // Only the factories behind `run` refused this one before `check` built the run too.
      {"nav: {depth_median_window: 4}", ": nav.mapping: CloudFilterConfig.median: DepthMedianConfig: window must be odd"},
  };
  for (const auto& [overrides, expected] : cases) {
    const std::string path = WriteScenario("bad_override", head + overrides + "\n");
    for (const char* cmd : {"check", "config", "run"}) {
      const Outcome o = RunBipednav(std::string(cmd) + " '" + path + "'");
      EXPECT_EQ(o.exit_code, 2) << cmd << " accepted " << overrides;
      EXPECT_EQ(FirstLine(o.err).rfind(path + expected, 0), 0u) << cmd << ": " << overrides << "\n" << o.err;
    }
  }
}

TEST(OneValidationPath, CheckAcceptsWhatRunAccepts) {
  const std::string path = WriteScenario("good_overrides", R"(
name: good_overrides
duration: 0.5
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [2, 0, 0]}]
nav: {max_vel_x: 0.3, depth_median_window: 5, use_lidar: true}
sensors: {lidar: {rate_hz: 5}, depth: {width: 64, height: 48}}
)");
  EXPECT_EQ(RunBipednav("check '" + path + "'").exit_code, 0);
  EXPECT_EQ(RunBipednav("run '" + path + "' --localization ground_truth").exit_code, 1);  // a timeout, not bad input
}

TEST(MetricsOnEveryPath, ARunThatCannotStartStillWritesFailedMetrics) {
  const std::string scenario = Scenario("paper_hw_static.yaml");
  struct Case {
    std::string host;
    std::string reason;
  };
  for (const Case& c : {Case{"127.0.0.1:1", "refused"}, Case{"no-such-digit.invalid", "resolve"}}) {
    const std::string metrics = ::testing::TempDir() + "/not_started_" + std::to_string(getpid()) + ".json";
    std::remove(metrics.c_str());
    const Outcome o = RunBipednav("run " + scenario + " --controller digit --digit-host " + c.host + " --metrics '" +
                                  metrics + "'");
    EXPECT_EQ(o.exit_code, 1) << o.err;
    const nlohmann::json m = ReadMetrics(metrics);
    ASSERT_FALSE(m.is_discarded()) << c.host << ": no metrics\n" << o.err;
    EXPECT_EQ(m["outcome"], "failed");
    EXPECT_EQ(m["scenario"], "paper_hw_static");
    EXPECT_EQ(m["success"], false);
    EXPECT_EQ(m["sim_time_s"], 0.0);
    EXPECT_TRUE(m["min_clearance_m"].is_null());  // not measured
    const std::string detail = m["outcome_detail"];
    EXPECT_EQ(detail.rfind("the run could not start: Digit link: ", 0), 0u) << detail;
    EXPECT_NE(detail.find(c.reason), std::string::npos) << detail;
  }
}

TEST(MetricsOnEveryPath, BadHostSyntaxIsBadInputWithOneClearMessage) {
  const Outcome o = RunBipednav("run " + Scenario("paper_hw_static.yaml") + " --controller digit --digit-host ws://127.0.0.1:8080");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_TRUE(Contains(o.err, "bipednav run: --digit-host: 'ws://127.0.0.1:8080': give HOST[:PORT] without the 'ws://' scheme"))
      << o.err;
  EXPECT_FALSE(Contains(o.err, "--digit-host: --digit-host")) << o.err;
}

}  // namespace
}  // namespace bipednav
