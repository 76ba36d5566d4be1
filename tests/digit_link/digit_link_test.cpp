// DigitLink against the fake Digit: handshake, velocity integration, closed loop, watchdog.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/digit_link/link_test_util.hpp"

namespace bipednav::sim::digit_test {
namespace {

TEST(DigitLink, HandshakeGrantsPrivilegeAndReadsTheStartPose) {
  FakeDigit fake;
  fake.SetPose(Pose2D{1.5, -2.0, 0.75});
  auto link = DigitLink::Create(FakeConfig(fake));
  ASSERT_TRUE(link.ok()) << link.error();
  EXPECT_EQ((*link)->Name(), "digit");
  EXPECT_TRUE((*link)->RequiresRealtime());
  EXPECT_TRUE((*link)->Update(0.0).ok);
  const BaseState s = (*link)->State();
  EXPECT_NEAR(s.base_in_world.translation().x(), 1.5, 1e-12);
  EXPECT_NEAR(s.base_in_world.translation().y(), -2.0, 1e-12);
  EXPECT_NEAR(s.base_in_world.translation().z(), 1.0, 1e-12);
  EXPECT_NEAR(YawOf(s), 0.75, 1e-12);
  EXPECT_EQ(fake.Connections(), 1);
  EXPECT_EQ(fake.PrivilegeRequests(), 1);
  EXPECT_TRUE(fake.SawSubprotocol());
  EXPECT_TRUE((*link)->Stats().connected);
  link->reset();
  EXPECT_TRUE(fake.Violations().empty()) << fake.Violations().front();
}

TEST(DigitLink, ConnectsByHostName) {
  FakeDigit fake;
  auto config = DigitLinkConfigForHost("localhost:" + std::to_string(fake.port()), FakeConfig(fake));
  ASSERT_TRUE(config.ok()) << config.error();
  auto link = DigitLink::Create(*config);
  ASSERT_TRUE(link.ok()) << link.error();
  EXPECT_TRUE((*link)->Update(0.0).ok);
  EXPECT_EQ(fake.Connections(), 1);
}

TEST(DigitLink, CommandedVelocityIntegratesIntoTheReportedPose) {
  FakeDigit fake;
  const Pose2D start{0.5, 0.5, 0.6};
  fake.SetPose(start);
  auto created = DigitLink::Create(FakeConfig(fake));
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  // Drive straight ahead (in the body frame) for a while, then stop.
  Drive(link, 0.4, [&](double) { link.SetVelocityCommand(Twist2D{0.5, 0.0, 0.0}, 0.0); },
        [] { return false; });
  link.Stop(0.0);
  // Wait until the robot has stopped and the link reports the fake's final pose.
  Pose2D truth;
  const bool settled = Drive(link, 2.0, [](double) {}, [&] {
    truth = fake.TruePose();
    const BaseState s = link.State();
    return std::abs(s.base_in_world.translation().x() - truth.x) < 1e-12 &&
           std::abs(s.base_in_world.translation().y() - truth.y) < 1e-12 && !fake.Moves().empty() &&
           LastVelocity(fake).vx == 0.0;
  });
  ASSERT_TRUE(settled);
  const double dx = truth.x - start.x;
  const double dy = truth.y - start.y;
  EXPECT_GT(std::hypot(dx, dy), 0.1);                    // it moved ...
  EXPECT_NEAR(std::atan2(dy, dx), start.yaw, 1e-9);      // ... along its heading
  EXPECT_NEAR(YawOf(link.State()), start.yaw, 1e-9);     // without turning
  EXPECT_TRUE(link.Update(1.0).ok);
}

TEST(DigitLink, LateralAndYawCommandsFollowTheBodyFrame) {
  FakeDigit fake;
  fake.SetPose(Pose2D{0.0, 0.0, M_PI / 2});
  auto created = DigitLink::Create(FakeConfig(fake));
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  // Facing +y, a leftward (vy > 0) step moves the robot towards -x.
  Drive(link, 0.3, [&](double) { link.SetVelocityCommand(Twist2D{0.0, 0.2, 0.0}, 0.0); }, [] { return false; });
  link.Stop(0.0);
  ASSERT_TRUE(WaitUntilStopped(link, fake));
  const Pose2D truth = fake.TruePose();
  EXPECT_LT(truth.x, -0.02);
  EXPECT_NEAR(truth.y, 0.0, 1e-9);
  // Turning in place only changes yaw.
  Drive(link, 0.3, [&](double) { link.SetVelocityCommand(Twist2D{0.0, 0.0, 0.5}, 0.0); }, [] { return false; });
  link.Stop(0.0);
  ASSERT_TRUE(WaitUntilStopped(link, fake));
  const Pose2D turned = fake.TruePose();
  EXPECT_GT(AngleDiff(turned.yaw, M_PI / 2), 0.05);
  EXPECT_NEAR(turned.x, truth.x, 1e-9);
  EXPECT_NEAR(turned.y, truth.y, 1e-9);
}

TEST(DigitLink, ClosedLoopDrivesToAGoalPoint) {
  FakeDigit fake;
  fake.SetPose(Pose2D{0.0, 0.0, 0.0});
  fake.SetTimeScale(4.0);  // the fake world runs 4x faster than the wall clock
  DigitLinkConfig config = FakeConfig(fake);
  config.max_vel_x = 0.5;
  auto created = DigitLink::Create(config);
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  const double gx = 2.0, gy = 1.0;
  // A proportional go-to-point controller stands in for the navigator.
  auto distance = [&] {
    const Eigen::Vector3d p = PositionOf(link);
    return std::hypot(gx - p.x(), gy - p.y());
  };
  const bool reached = Drive(
      link, 20.0,
      [&](double) {
        const BaseState s = link.State();
        const Eigen::Vector3d p = s.base_in_world.translation();
        const double heading_error = AngleDiff(std::atan2(gy - p.y(), gx - p.x()), YawOf(s));
        const double v = std::abs(heading_error) < 0.5 ? std::min(0.5, 0.8 * distance()) : 0.0;
        link.SetVelocityCommand(Twist2D{v, 0.0, std::clamp(2.0 * heading_error, -1.0, 1.0)}, 0.0);
      },
      [&] { return distance() < 0.05; });
  link.Stop(0.0);
  ASSERT_TRUE(reached) << "still " << distance() << " m from the goal";
  const Pose2D truth = fake.TruePose();
  EXPECT_LT(std::hypot(gx - truth.x, gy - truth.y), 0.1);  // the fake's own integration agrees
  EXPECT_TRUE(link.Update(0.0).ok);
  const auto moves = fake.Moves();
  EXPECT_TRUE(std::all_of(moves.begin(), moves.end(), [](const FakeDigit::Move& m) { return m.privileged; }));
  EXPECT_TRUE(std::all_of(moves.begin(), moves.end(), [](const FakeDigit::Move& m) { return m.velocity.vx <= 0.5; }));
}

TEST(DigitLink, CommandsAreClampedAndNonFiniteOnesBecomeZero) {
  FakeDigit fake;
  DigitLinkConfig config = FakeConfig(fake);
  config.max_vel_x = 0.4;
  config.max_vel_y = 0.1;
  config.max_vel_theta = 0.3;
  auto created = DigitLink::Create(config);
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  link.SetVelocityCommand(Twist2D{5.0, -5.0, 5.0}, 0.0);
  ASSERT_TRUE(Drive(link, 1.0, [](double) {}, [&] {
    const auto m = fake.Moves();
    return !m.empty() && m.back().velocity.vx != 0.0;
  }));
  const auto clamped = LastVelocity(fake);
  EXPECT_DOUBLE_EQ(clamped.vx, 0.4);
  EXPECT_DOUBLE_EQ(clamped.vy, -0.1);
  EXPECT_DOUBLE_EQ(clamped.wz, 0.3);
  link.SetVelocityCommand(Twist2D{std::nan(""), 0.2, 0.0}, 0.0);
  ASSERT_TRUE(Drive(link, 1.0, [](double) {}, [&] { return LastVelocity(fake).vx == 0.0; }));
  EXPECT_EQ(LastVelocity(fake).vy, 0.0);
  EXPECT_NE(link.Stats().last_warning.find("non-finite"), std::string::npos);
}

TEST(DigitLink, WatchdogSendsZeroVelocityWhenCommandsStop) {
  FakeDigit fake;
  DigitLinkConfig config = FakeConfig(fake);
  config.watchdog_timeout = 0.2;
  auto created = DigitLink::Create(config);
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  link.SetVelocityCommand(Twist2D{0.3, 0.0, 0.1}, 0.0);
  // The navigator goes quiet; Update keeps being called.
  auto zero_after_motion = [&] {
    const auto moves = fake.Moves();
    auto moving = std::find_if(moves.begin(), moves.end(), [](const FakeDigit::Move& m) { return m.velocity.vx > 0.0; });
    return moving != moves.end() && std::any_of(moving, moves.end(), [](const FakeDigit::Move& m) {
             return m.velocity.vx == 0.0 && m.velocity.vy == 0.0 && m.velocity.wz == 0.0;
           });
  };
  ASSERT_TRUE(Drive(link, 2.0, [](double) {}, zero_after_motion));
  EXPECT_GE(link.Stats().watchdog_trips, 1);
  EXPECT_TRUE(link.Update(0.0).ok);  // the watchdog is a safety action, not a failure
  // The robot has stopped: its pose no longer changes.
  Drive(link, 0.1, [](double) {}, [] { return false; });
  const Pose2D a = fake.TruePose();
  Drive(link, 0.1, [](double) {}, [] { return false; });
  const Pose2D b = fake.TruePose();
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.yaw, b.yaw);
  // A new command resumes motion.
  link.SetVelocityCommand(Twist2D{0.2, 0.0, 0.0}, 0.0);
  EXPECT_TRUE(Drive(link, 1.0, [](double) {}, [&] { return LastVelocity(fake).vx == 0.2; }));
}

TEST(DigitLink, StateStampsNewPosesWithSimTimeAndMeasuresVelocity) {
  FakeDigit fake;
  auto created = DigitLink::Create(FakeConfig(fake));
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  link.Update(0.0);
  EXPECT_EQ(link.State().stamp, 0.0);
  const bool measured = Drive(link, 2.0, [&](double) { link.SetVelocityCommand(Twist2D{0.4, 0.0, 0.0}, 0.0); },
                              [&] { return link.State().velocity.vx > 0.2; });
  EXPECT_TRUE(measured);
  EXPECT_GT(link.State().stamp, 0.0);
  EXPECT_NEAR(link.State().velocity.vy, 0.0, 1e-9);
}

}  // namespace
}  // namespace bipednav::sim::digit_test
