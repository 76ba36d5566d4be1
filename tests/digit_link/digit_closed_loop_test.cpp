// `bipednav run --controller digit` against the fake Digit served here on 127.0.0.1 (issue 9):
// a paper scenario reaches its goal closed-loop through the JSON API with the simulated sensors
// following the robot's reported pose; a connection dropped mid-run ends the run cleanly (exit 1)
// with the metrics still written and the reason in them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "tests/digit_link/fake_digit.hpp"

namespace bipednav::sim::digit_test {
namespace {

int RunBipednav(const std::string& args) {
  const std::string cmd = std::string("'") + BIPEDNAV_BINARY + "' " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

const std::string kScenario = std::string(BIPEDNAV_SOURCE_DIR) + "/scenarios/paper_hw_static.yaml";

TEST(DigitClosedLoop, PaperScenarioReachesItsGoalThroughTheJsonApi) {
  FakeDigit fake;
  fake.SetPose(Pose2D{1.0, 4.3, 0.0});  // the scenario's start
  const std::string metrics = ::testing::TempDir() + "/digit_loop_" + std::to_string(getpid()) + ".json";
  const int code = RunBipednav("run '" + kScenario + "' --controller digit --digit-host 127.0.0.1:" +
                               std::to_string(fake.port()) + " --metrics '" + metrics + "'");
  const nlohmann::json m = ReadJson(metrics);
  ASSERT_FALSE(m.is_discarded());
  EXPECT_EQ(code, 0) << m.dump(2);
  EXPECT_EQ(m["outcome"], "succeeded") << m["outcome_detail"];
  const Pose2D p = fake.TruePose();  // where the fake robot really walked to
  EXPECT_NEAR(p.x, 9.0, 0.25);
  EXPECT_NEAR(p.y, 4.0, 0.25);
  EXPECT_GT(fake.Moves().size(), 100u);
}

TEST(DigitClosedLoop, DroppedConnectionEndsTheRunCleanlyWithMetrics) {
  FakeDigit fake;
  fake.SetPose(Pose2D{1.0, 4.3, 0.0});
  const std::string metrics = ::testing::TempDir() + "/digit_drop_" + std::to_string(getpid()) + ".json";
  std::thread dropper([&fake] {
    std::this_thread::sleep_for(std::chrono::seconds(3));
    fake.StopListening();
    fake.DropConnections();
  });
  const int code = RunBipednav("run '" + kScenario + "' --controller digit --digit-host 127.0.0.1:" +
                               std::to_string(fake.port()) + " --metrics '" + metrics + "'");
  dropper.join();
  EXPECT_EQ(code, 1);
  const nlohmann::json m = ReadJson(metrics);
  ASSERT_FALSE(m.is_discarded());
  EXPECT_EQ(m["outcome"], "failed");
  EXPECT_NE(m["outcome_detail"].get<std::string>().find("lost"), std::string::npos) << m["outcome_detail"];
  EXPECT_LT(m["sim_time_s"].get<double>(), 10.0);
}

TEST(DigitClosedLoop, RefusedConnectionIsAClearError) {
  FakeDigit fake;
  const std::uint16_t port = fake.port();
  fake.StopListening();
  EXPECT_EQ(RunBipednav("run '" + kScenario + "' --controller digit --digit-host 127.0.0.1:" + std::to_string(port)), 1);
  EXPECT_EQ(RunBipednav("run '" + kScenario + "' --controller digit"), 2);  // no --digit-host
}

}  // namespace
}  // namespace bipednav::sim::digit_test
