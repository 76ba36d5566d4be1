// The input limits of a scenario (issue 20): inputs that crashed, hung or took minutes are
// refused with the key and the line, and the message stays short.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "sim/scenario/scenario_loader.hpp"

namespace bipednav::sim {
namespace {

const std::string kTail = "duration: 30\nrobot: {start: [0, 0, 0]}\ngoals: [{time: 0, pose: [3, 0, 0]}]\n";

std::string Refusal(const std::string& text) {
  const Result<Scenario> r = ParseScenario(text, "big.yaml");
  EXPECT_FALSE(r.ok());
  if (r.ok()) return "";
  for (std::size_t start = 0, end; start < r.error().size(); start = end + 1) {
    end = r.error().find('\n', start);
    if (end == std::string::npos) end = r.error().size();
    EXPECT_LE(end - start, 300u) << "a message line of " << end - start << " characters";
  }
  return r.error();
}

TEST(ScenarioLimits, AVeryLongNameIsRefusedWithoutARegex) {
  // 30 000 characters overflowed the stack inside std::regex_match before the fix.
  const std::string e = Refusal("name: " + std::string(30000, 'a') + "\n" + kTail);
  EXPECT_EQ(e, "big.yaml:1: name: a value of 30000 characters (the limit is 10000)");
  const std::string e2 = Refusal("name: " + std::string(200, 'a') + "\n" + kTail);
  EXPECT_EQ(e2, "big.yaml:1: name: at most 128 characters, got 200");
  const std::string e3 = Refusal("name: abc-" + std::string(100, 'd') + "\n" + kTail);
  EXPECT_NE(e3.find("name: must match [a-z0-9_]+, got 'abc-ddd"), std::string::npos) << e3;
}

TEST(ScenarioLimits, DeepNestingIsRefusedAtTheLimit) {
  const std::string e = Refusal("name: x\n" + kTail + "nav: " + std::string(1000, '[') + std::string(1000, ']') + "\n");
  EXPECT_NE(e.find("big.yaml:5: nav[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("nest deeper than 16 levels"), std::string::npos) << e;
}

TEST(ScenarioLimits, AliasedObstacleListIsRefusedBeforeItExpands) {
  // 100 000 aliases of one obstacle passed `check` and stalled `run` before the fix.
  std::string text = "name: x\n" + kTail + "world:\n  obstacles:\n  - &o {shape: cylinder, xy: [10, 10], radius: 0.1, height: 1}\n";
  for (int i = 0; i < 100000; ++i) text += "  - *o\n";
  const std::string e = Refusal(text);
  EXPECT_NE(e.find("world.obstacles["), std::string::npos) << e;
  EXPECT_NE(e.find("more than 100000 nodes once its aliases are expanded"), std::string::npos) << e;
}

TEST(ScenarioLimits, ObstacleAndWaypointCountsAreBounded) {
  std::string text = "name: x\n" + kTail + "world:\n  obstacles:\n";
  for (int i = 0; i < 1001; ++i) text += "  - {shape: cylinder, xy: [50, " + std::to_string(i) + "], radius: 0.1, height: 1}\n";
  EXPECT_EQ(Refusal(text), "big.yaml:7: world.obstacles: at most 1000 entries, got 1001");
  std::string waypoints;
  for (int i = 0; i < 1001; ++i) waypoints += std::string(i ? ", " : "") + "[50, " + std::to_string(i % 100) + "]";
  const std::string e = Refusal("name: x\n" + kTail + "world:\n  obstacles:\n  - {shape: cylinder, radius: 0.1, height: 1, "
                                "motion: {speed: 1, waypoints: [" + waypoints + "]}}\n");
  EXPECT_NE(e.find("world.obstacles[0].motion.waypoints: at most 1000 entries, got 1001"), std::string::npos) << e;
}

TEST(ScenarioLimits, AHugeValueIsNotEchoed) {
  const std::string e = Refusal("name: x\n" + kTail + "success: {xy_tolerance: " + std::string(9000, '9') + "}\n");
  EXPECT_NE(e.find("success.xy_tolerance: expected a number, got '999"), std::string::npos) << e;
  EXPECT_NE(e.find("(9000 characters)"), std::string::npos) << e;
}

TEST(ScenarioLimits, TimesSpeedsAndSizesAreBounded) {
  EXPECT_EQ(Refusal("name: x\nduration: 1e9\nrobot: {start: [0, 0, 0]}\ngoals: [{time: 0, pose: [3, 0, 0]}]\n"),
            "big.yaml:2: duration: must be in (0, 86400] s, got 1000000000");
  EXPECT_NE(Refusal("name: x\n" + kTail + "world: {obstacles: [{shape: box, xy: [5, 5], size: [1, 1e6], height: 1}]}\n")
                .find("world.obstacles[0].size[1]: must be in [-1000, 1000] m (the world bound), got 1000000"),
            std::string::npos);
  EXPECT_NE(Refusal("name: x\n" + kTail + "world: {obstacles: [{shape: cylinder, radius: 0.1, height: 1, "
                    "motion: {waypoints: [[5, 5]], speed: 1e6}}]}\n")
                .find("motion.speed: must be in (0, 100] m/s, got 1000000"),
            std::string::npos);
  EXPECT_NE(Refusal("name: x\nduration: 30\nrobot: {start: [0, 0, 1e6]}\ngoals: [{time: 0, pose: [3, 0, 0]}]\n")
                .find("robot.start[2]: must be in [-100, 100] rad, got 1000000"),
            std::string::npos);
}

TEST(ScenarioLimits, AFileOverOneMebibyteIsRefusedUnread) {
  // 10^6 goals in 50 MB took more than 20 s before the fix.
  const std::string path = ::testing::TempDir() + "/big_scenario_" + std::to_string(getpid()) + ".yaml";
  {
    std::ofstream out(path);
    out << "name: x\nduration: 30\nrobot: {start: [0, 0, 0]}\ngoals:\n";
    for (int i = 0; i < 60000; ++i) out << "  - {time: 0, pose: [1, 1, 0]}\n";
  }
  const Result<Scenario> r = LoadScenario(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find(path + ": cannot read the scenario file: it has "), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("(the limit is 1 MiB)"), std::string::npos) << r.error();
  std::remove(path.c_str());
}

}  // namespace
}  // namespace bipednav::sim
