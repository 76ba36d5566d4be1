// `bipednav run --controller digit` against the fake Digit served here on 127.0.0.1 (issues 9
// and 20): a paper scenario reaches its goal closed-loop through the JSON API with the simulated
// sensors following the robot's reported pose, even when the robot sends a message nested
// 100 000 deep; every way the link can fail before or during the run, and SIGINT/SIGTERM, end the
// run (exit 1) with the metrics written and the reason in them, and a robot that was walking is
// sent a stop.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "tests/cli/child_process.hpp"
#include "tests/digit_link/fake_digit.hpp"
#include "tests/digit_link/trickle_server.hpp"

namespace bipednav::sim::digit_test {
namespace {

using Clock = std::chrono::steady_clock;

const std::string kScenario = std::string(BIPEDNAV_SOURCE_DIR) + "/scenarios/paper_hw_static.yaml";
const Pose2D kStart{1.0, 4.3, 0.0};  // the scenario's start

std::string Temp(const std::string& name) {
  return ::testing::TempDir() + "/digit_loop_" + std::to_string(getpid()) + "_" + name;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool IsZero(const Twist2D& v) { return v.vx == 0.0 && v.vy == 0.0 && v.wz == 0.0; }

/// `bipednav run` of the scenario against a server on `port`, with the metrics going to a file.
/// Tests not about the robot-side watchdog relax it to 1 s (`--digit-watchdog`): on a loaded
/// test machine the default 0.2 s can trip on scheduling delays alone.
struct DigitRun {
  DigitRun(std::uint16_t port, const std::string& name, const std::string& watchdog = "1.0")
      : metrics(Temp(name + ".json")),
        err(Temp(name + ".err")),
        child({BIPEDNAV_BINARY, "run", kScenario, "--controller", "digit", "--digit-host",
               "127.0.0.1:" + std::to_string(port), "--metrics", metrics, "--digit-watchdog", watchdog},
              Temp(name + ".out"), err) {}
  std::string metrics;
  std::string err;
  test::ChildProcess child;
};

/// Waits until the robot has been commanded to move (the run loop is going).
bool WaitUntilWalking(const FakeDigit& fake, double limit_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(limit_s);
  while (Clock::now() < deadline) {
    for (const auto& m : fake.Moves()) {
      if (m.velocity.vx > 0.05) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// The last command the fake got is a stop; prints how long after `fault` the first stop came.
void ExpectStoppedAfter(const FakeDigit& fake, Clock::time_point fault, const std::string& what) {
  const auto moves = fake.Moves();
  ASSERT_FALSE(moves.empty());
  EXPECT_TRUE(IsZero(moves.back().velocity)) << what << ": the last command is not a stop";
  for (const auto& m : moves) {
    if (m.when >= fault && IsZero(m.velocity)) {
      std::cout << what << ": first stop command " << std::chrono::duration<double, std::milli>(m.when - fault).count()
                << " ms after the fault\n";
      return;
    }
  }
  ADD_FAILURE() << what << ": no stop command after the fault";
}

/// The run ended as failed with the metrics written, naming `reason`.
void ExpectFailedWithMetrics(DigitRun& run, const std::string& reason) {
  const auto status = run.child.Wait(60.0);
  ASSERT_TRUE(status.has_value()) << "still running";
  EXPECT_EQ(*status, 1) << ReadText(run.err);
  const nlohmann::json m = ReadJson(run.metrics);
  ASSERT_FALSE(m.is_discarded()) << "no metrics\n" << ReadText(run.err);
  EXPECT_EQ(m["outcome"], "failed");
  EXPECT_NE(m["outcome_detail"].get<std::string>().find(reason), std::string::npos) << m["outcome_detail"];
}

TEST(DigitClosedLoop, PaperScenarioReachesItsGoalThroughTheJsonApi) {
  FakeDigit fake;
  fake.SetPose(kStart);
  DigitRun run(fake.port(), "goal");
  ASSERT_TRUE(WaitUntilWalking(fake, 30.0));
  // A frame nested 100 000 deep crashed the link before the fix; now it is one malformed message.
  fake.SendRaw("[\"robot-status\", {\"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}]");
  const auto status = run.child.Wait(180.0);
  ASSERT_TRUE(status.has_value());
  const nlohmann::json m = ReadJson(run.metrics);
  ASSERT_FALSE(m.is_discarded()) << ReadText(run.err);
  EXPECT_EQ(*status, 0) << m.dump(2);
  EXPECT_EQ(m["outcome"], "succeeded") << m["outcome_detail"];
  const Pose2D p = fake.TruePose();  // where the fake robot really walked to
  EXPECT_NEAR(p.x, 9.0, 0.25);
  EXPECT_NEAR(p.y, 4.0, 0.25);
  EXPECT_GT(fake.Moves().size(), 100u);
  EXPECT_TRUE(IsZero(fake.Moves().back().velocity));
}

TEST(DigitClosedLoop, DroppedConnectionEndsTheRunCleanlyWithMetrics) {
  FakeDigit fake;
  fake.SetPose(kStart);
  DigitRun run(fake.port(), "drop");
  ASSERT_TRUE(WaitUntilWalking(fake, 30.0));
  fake.StopListening();
  fake.DropConnections();
  ExpectFailedWithMetrics(run, "lost");
}

TEST(DigitClosedLoop, RobotGoingSilentMidRunIsStoppedAndEndsTheRun) {
  FakeDigit fake;
  fake.SetPose(kStart);
  DigitRun run(fake.port(), "silent", "0.2");
  ASSERT_TRUE(WaitUntilWalking(fake, 30.0));
  const auto fault = Clock::now();
  fake.SetKinematicsMode(FakeDigit::KinematicsMode::kSilent);
  ExpectFailedWithMetrics(run, "went silent");
  EXPECT_NE(ReadJson(run.metrics)["outcome_detail"].get<std::string>().find("robot-side watchdog 0.2 s"), std::string::npos);
  ExpectStoppedAfter(fake, fault, "silent robot");
}

TEST(DigitClosedLoop, RefusedMotionCommandEndsTheRun) {
  FakeDigit fake;
  fake.SetPose(kStart);
  DigitRun run(fake.port(), "refused_move");
  ASSERT_TRUE(WaitUntilWalking(fake, 30.0));
  const auto fault = Clock::now();
  fake.SetRefuseMoves(true);
  ExpectFailedWithMetrics(run, "refused action-move");
  ExpectStoppedAfter(fake, fault, "refused motion");
}

TEST(DigitClosedLoop, SignalsStopTheRobotAndEndTheRunWithMetrics) {
  for (const int signal : {SIGINT, SIGTERM}) {
    FakeDigit fake;
    fake.SetPose(kStart);
    DigitRun run(fake.port(), "signal");
    ASSERT_TRUE(WaitUntilWalking(fake, 30.0));
    const auto fault = Clock::now();
    run.child.Signal(signal);
    const std::string name = signal == SIGINT ? "SIGINT" : "SIGTERM";
    ExpectFailedWithMetrics(run, "stopped by " + name);
    ExpectStoppedAfter(fake, fault, name);
  }
}

TEST(DigitClosedLoop, EveryHandshakeFailureWritesFailedMetrics) {
  struct Case {
    std::string name;
    std::function<void(FakeDigit&)> setup;
    std::string reason;
  };
  const std::vector<Case> cases = {
      {"closed", [](FakeDigit& f) { f.SetCloseOnOpen(true); }, "connection closed"},  // in or right after the opening
      {"malformed", [](FakeDigit& f) { f.SetPrivilegeMode(FakeDigit::PrivilegeMode::kMalformed); }, "malformed"},
      {"silent", [](FakeDigit& f) { f.SetPrivilegeMode(FakeDigit::PrivilegeMode::kSilent); }, "not granted within 3 s"},
      {"refused privilege", [](FakeDigit& f) { f.SetPrivilegeMode(FakeDigit::PrivilegeMode::kError); },
       "refused request-privilege"},
  };
  for (const Case& c : cases) {
    FakeDigit fake;
    c.setup(fake);
    DigitRun run(fake.port(), "handshake");
    ExpectFailedWithMetrics(run, "the run could not start: Digit link: ");
    EXPECT_NE(ReadJson(run.metrics)["outcome_detail"].get<std::string>().find(c.reason), std::string::npos)
        << c.name << ": " << ReadJson(run.metrics)["outcome_detail"];
    EXPECT_TRUE(fake.Moves().empty()) << c.name;
  }
  TrickleServer trickle;
  DigitRun run(trickle.port(), "trickle");
  ExpectFailedWithMetrics(run, "timed out");
}

TEST(DigitClosedLoop, SignalDuringTheHandshakeEndsItAtOnceWithMetrics) {
  FakeDigit fake;
  fake.SetPrivilegeMode(FakeDigit::PrivilegeMode::kSilent);  // the handshake would wait 3 s
  DigitRun run(fake.port(), "handshake_signal");
  // Signalled once the run is inside the privilege request (not after a fixed delay: on a
  // loaded machine the program may not have reached the handshake yet).
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (fake.PrivilegeRequests() == 0 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GT(fake.PrivilegeRequests(), 0) << "the run never asked for the privilege";
  run.child.Signal(SIGTERM);
  ExpectFailedWithMetrics(run, "stopped during the privilege request (stopped by SIGTERM)");
}

TEST(DigitClosedLoop, RefusedConnectionIsAClearError) {
  std::uint16_t port = 0;
  {
    FakeDigit gone;  // a port that was just free: nothing listens on it once the fake is gone
    port = gone.port();
  }
  DigitRun run(port, "refused");
  ExpectFailedWithMetrics(run, "refused");
  test::ChildProcess no_host({BIPEDNAV_BINARY, "run", kScenario, "--controller", "digit"}, Temp("nh.out"), Temp("nh.err"));
  EXPECT_EQ(no_host.Wait(30.0), std::optional<int>(2));  // no --digit-host
}

}  // namespace
}  // namespace bipednav::sim::digit_test
