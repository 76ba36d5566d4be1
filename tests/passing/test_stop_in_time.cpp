// Stop in time against its equations and against a brute-force walk: a point robot that reacts
// after reaction_time and brakes at brake_decel must come to rest before the gap to a pedestrian
// falls below min_gap, whether the pedestrian stands or walks towards it.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "nav/planning/passing/stop_in_time.hpp"

namespace bipednav::planning {
namespace {

StopInTime Governor() { return StopInTime::Create(StopInTimeConfig{}).value(); }  // r 0.3, gap 0.1, τ 0.35, a 0.6

Mover Person(double x, double y, double vx, double vy, int id = 1) {
  return Mover{id, Eigen::Vector2d(x, y), Eigen::Vector2d(vx, vy), 0.25, 0.25};
}

TEST(StopInTime, AllowedSpeedStopsExactlyAtTheMinimumGap) {
  const StopInTime g = Governor();
  const double a = 0.6, tau = 0.35;
  for (double gap : {0.2, 0.5, 1.0, 3.0}) {
    for (double w : {0.0, 0.3, 0.8}) {
      const double c = g.AllowedClosingSpeed(gap, w);
      if (gap - 0.1 - w * tau <= 0.0) {
        EXPECT_EQ(c, 0.0);
        continue;
      }
      // Robot: c τ + c²/(2a); mover while the robot stops: w (τ + c/a).
      EXPECT_NEAR(c * tau + c * c / (2 * a) + w * (tau + c / a), gap - 0.1, 1e-12) << gap << " " << w;
    }
  }
  EXPECT_EQ(g.AllowedClosingSpeed(0.05, 0.0), 0.0);
  EXPECT_EQ(g.AllowedClosingSpeed(-0.2, 0.0), 0.0);
}

// Robot on the x axis commanded `cruise` towards a pedestrian; the command (re-limited every
// 0.1 s) reaches the walker 0.25 s later and its speed follows at most 0.6 m/s² (0.1 + 0.25 =
// reaction_time). Returns the smallest gap and the robot's speed when it occurred.
struct Approach {
  double min_gap = 1e9;
  double speed_at_min_gap = 0.0;
};
Approach Walk(Mover m, double cruise) {
  const StopInTime g = Governor();
  double x = 0.0, v = cruise;
  std::deque<double> pending(25, cruise);  // 0.25 s of commands in flight at 10 ms
  double command = cruise;
  Approach out;
  for (int step = 0; step < 3000; ++step) {  // 30 s at 10 ms
    if (step % 10 == 0) command = g.Limit(Pose2D{x, 0.0, 0.0}, Twist2D{v, 0.0, 0.0}, Twist2D{cruise, 0.0, 0.0}, {m}).command.vx;
    pending.push_back(command);
    const double target = pending.front();
    pending.pop_front();
    v += std::clamp(target - v, -0.6 * 0.01, 0.6 * 0.01);
    x += v * 0.01;
    m.position += m.velocity * 0.01;
    const double gap = (m.position - Eigen::Vector2d(x, 0.0)).norm() - 0.55;
    if (gap < out.min_gap) {
      out.min_gap = gap;
      out.speed_at_min_gap = v;
    }
    if (gap < 0.0) break;
  }
  return out;
}

TEST(StopInTime, RobotComesToRestBeforeAStandingPedestrian) {
  const Approach a = Walk(Person(4.0, 0.0, 0.0, 0.0), 0.5);
  EXPECT_GE(a.min_gap, 0.1 - 0.02);  // the 10 Hz command and 10 ms walk discretise the bound
  EXPECT_LT(a.min_gap, 0.3);  // and does not stop far away either
  EXPECT_LT(a.speed_at_min_gap, 0.02);  // creeping at most (social metrics: at fault from 0.02 m/s)
}

TEST(StopInTime, RobotIsStandingWhenAHeadOnPedestrianArrives) {
  // The pedestrian walks on through the robot's position (scripted): the robot cannot avoid
  // contact by braking, but it is at rest when contact comes (the pedestrian is at fault).
  const Approach a = Walk(Person(6.0, 0.0, -0.8, 0.0), 0.5);
  EXPECT_NEAR(a.speed_at_min_gap, 0.0, 1e-9);
}

TEST(StopInTime, APedestrianWhoWalksPastCountsOnlyTheRobotsApproach) {
  const StopInTime g = Governor();
  const Twist2D cmd{0.5, 0.0, 0.2};
  // 1 m ahead, 0.7 m to the side, walking -x: misses a standing robot by 0.7 > 0.3 + 0.25 + 0.1,
  // so only the robot's closing speed 0.5 / |d| counts, and that is allowed at this gap.
  const double dist = std::hypot(1.0, 0.7);
  ASSERT_GT(g.AllowedClosingSpeed(dist - 0.55, 0.0), 0.5 / dist);
  EXPECT_DOUBLE_EQ(g.Limit(Pose2D{}, cmd, cmd, {Person(1.0, 0.7, -0.8, 0.0)}).command.vx, 0.5);
  // 0.3 m to the side, the same walk reaches the robot: its approach counts.
  const double d2 = std::hypot(1.0, 0.3);
  const double allowed = g.AllowedClosingSpeed(d2 - 0.55, 0.8 / d2);
  const StopInTimeResult r = g.Limit(Pose2D{}, Twist2D{}, cmd, {Person(1.0, 0.3, -0.8, 0.0)});  // from standing
  EXPECT_NEAR(r.command.vx, 0.5 * allowed / (0.5 / d2), 1e-12);
  EXPECT_LT(r.command.vx, 0.5);
  EXPECT_DOUBLE_EQ(r.command.wz, 0.2);
}

TEST(StopInTime, APedestrianCrossingTheRobotsWayDoesNotStopItInTheLane) {
  const StopInTime g = Governor();
  const Twist2D cmd{0.5, 0.0, 0.0};
  // Crossing 0.3 m ahead, 0.8 m off, walking +y: its track runs through the robot, but walking on
  // escapes it. Counting its approach (w = 0.8 · 0.8 / |d|) would leave no room at all:
  const double dist = std::hypot(0.3, 0.8);
  ASSERT_EQ(g.AllowedClosingSpeed(dist - 0.55, 0.8 * 0.8 / dist), 0.0);
  // only the robot's own closing speed counts, and that is allowed.
  ASSERT_GT(g.AllowedClosingSpeed(dist - 0.55, 0.0), 0.5 * 0.3 / dist);
  EXPECT_DOUBLE_EQ(g.Limit(Pose2D{}, cmd, cmd, {Person(0.3, -0.8, 0.0, 0.8)}).command.vx, 0.5);
}

TEST(StopInTime, ARobotAlreadyTooFastGetsNoTranslation) {
  const StopInTime g = Governor();
  // Standing pedestrian 1 m ahead (gap 0.45): 0.5 m/s now is more than allowed: brake now,
  // even for a small commanded speed.
  ASSERT_LT(g.AllowedClosingSpeed(0.45, 0.0), 0.5);
  ASSERT_GT(g.AllowedClosingSpeed(0.45, 0.0), 0.1);
  EXPECT_EQ(g.Limit(Pose2D{}, Twist2D{0.5, 0.0, 0.0}, Twist2D{0.1, 0.0, 0.0}, {Person(1.0, 0.0, 0.0, 0.0)}).command.vx, 0.0);
  EXPECT_EQ(g.Limit(Pose2D{}, Twist2D{0.1, 0.0, 0.0}, Twist2D{0.1, 0.0, 0.0}, {Person(1.0, 0.0, 0.0, 0.0)}).command.vx, 0.1);
}

TEST(StopInTime, MoversBehindOrBesideDoNotLimitAndTheTurnRateIsKept) {
  const StopInTime g = Governor();
  // Behind the robot (heading +x), and straight to the side (closing component 0).
  const StopInTimeResult r =
      g.Limit(Pose2D{0.0, 0.0, 0.0}, Twist2D{0.5, 0.0, 0.3}, Twist2D{0.5, 0.0, 0.3}, {Person(-0.8, 0.0, 0.8, 0.0, 1), Person(0.0, 0.7, 0.0, 0.0, 2)});
  EXPECT_DOUBLE_EQ(r.command.vx, 0.5);
  EXPECT_DOUBLE_EQ(r.scale, 1.0);
  EXPECT_EQ(r.limiting_mover, -1);
  // Facing a pedestrian 0.6 m away (gap 0.05 < min_gap): translation stops, the turn stays.
  const StopInTimeResult s = g.Limit(Pose2D{0.0, 0.0, M_PI / 2}, Twist2D{}, Twist2D{0.4, 0.1, 0.3}, {Person(0.0, 0.6, 0.0, 0.0, 7)});
  EXPECT_EQ(s.command.vx, 0.0);
  EXPECT_EQ(s.command.vy, 0.0);
  EXPECT_DOUBLE_EQ(s.command.wz, 0.3);
  EXPECT_EQ(s.limiting_mover, 7);
}

TEST(StopInTime, RejectsBadConfig) {
  StopInTimeConfig c;
  c.brake_decel = 0.0;
  EXPECT_FALSE(StopInTime::Create(c));
  c = StopInTimeConfig{};
  c.min_gap = -0.1;
  EXPECT_FALSE(StopInTime::Create(c));
  c = StopInTimeConfig{};
  c.reaction_time = -1.0;
  EXPECT_FALSE(StopInTime::Create(c));
}

}  // namespace
}  // namespace bipednav::planning
