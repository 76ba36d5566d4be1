// Evasion against analytic encounters: a standing robot and a pedestrian whose straight track
// reaches it (from behind, head-on, crossing), one that passes wide, a walking robot, a wall
// behind the robot, and the rollout's touch time against the closed-form start from rest.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nav/common/cost_values.hpp"
#include "nav/planning/passing/evasion.hpp"

namespace bipednav::planning {
namespace {

Evasion Filter() { return Evasion::Create(EvasionConfig{}).value(); }

Mover Person(double x, double y, double vx, double vy, int id = 1) {
  return Mover{id, Eigen::Vector2d(x, y), Eigen::Vector2d(vx, vy), 0.25, 0.25};
}

const EvasionLimits kLimits{0.3, 0.5, 0.2, 0.0, 1.0};  // r, forward, back, sideways (none), yaw rate: TEB's defaults

TEST(Evasion, ValidateNamesTheBadField) {
  EvasionConfig c;
  c.threat_time = 0.0;
  ASSERT_FALSE(Evasion::Create(c));
  EXPECT_NE(Evasion::Create(c).error().find("threat_time"), std::string::npos);
  c = EvasionConfig{};
  c.blame_gap = 0.05;  // below safe_gap
  EXPECT_NE(Evasion::Create(c).error().find("blame_gap"), std::string::npos);
  c = EvasionConfig{};
  c.accel = 0.0;
  EXPECT_NE(Evasion::Create(c).error().find("accel"), std::string::npos);
}

TEST(Evasion, RolloutTouchesAStandingPersonWhenTheClosedFormSays) {
  // From rest, vx = 0.5 commanded: nothing for 0.35 s, then 0.6 m/s² up to 0.5 m/s. A standing
  // person 1.5 m ahead is touched when the robot has covered 1.5 − 0.55 = 0.95 m.
  const Evasion e = Filter();
  const Mover standing = Person(1.5, 0.0, 0.0, 0.0);
  const EvasionRollout r = e.Rollout(Pose2D{}, Twist2D{}, Twist2D{0.5, 0.0, 0.0}, {standing}, 0.3, nullptr);
  const double ramp = 0.5 / 0.6;                       // s to reach 0.5 m/s
  const double ramp_distance = 0.5 * 0.6 * ramp * ramp;  // 0.208 m
  const double t_touch = 0.35 + ramp + (0.95 - ramp_distance) / 0.5;
  EXPECT_NEAR(r.touch_time, t_touch, 0.1 + 1e-9);  // the rollout's 0.1 s steps
  EXPECT_GT(r.robot_closing, 0.45);                 // walking into the person
  // Standing still, it never touches.
  const EvasionRollout still = e.Rollout(Pose2D{}, Twist2D{}, Twist2D{}, {standing}, 0.3, nullptr);
  EXPECT_EQ(still.touch_time, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(still.min_gap, 0.95, 1e-12);
  EXPECT_EQ(still.robot_closing, 0.0);
}

TEST(Evasion, NoThreatFromAPedestrianWhoseTrackPassesWide) {
  const Evasion e = Filter();
  // Crossing 2 m ahead, and walking parallel 1.5 m to the side.
  for (const Mover& m : {Person(2.0, -2.0, 0.0, 0.8), Person(-2.0, 1.5, 0.8, 0.0)}) {
    const EvasionResult r = e.Filter(Pose2D{}, Twist2D{}, Twist2D{}, {m}, kLimits, nullptr, false);
    EXPECT_FALSE(r.threatened);
    EXPECT_FALSE(r.evading);
    EXPECT_EQ(r.command.vx, 0.0);
  }
  // A slow one (below min_mover_speed) stands: no threat, however it points.
  const EvasionResult slow = e.Filter(Pose2D{}, Twist2D{}, Twist2D{}, {Person(1.0, 0.0, -0.1, 0.0)}, kLimits, nullptr, false);
  EXPECT_FALSE(slow.threatened);
}

TEST(Evasion, AStandingRobotOvertakenFromBehindWalksOnOrTurnsAsideNeverBack) {
  const Evasion e = Filter();
  const Mover overtaker = Person(-1.6, 0.05, 0.8, 0.0);
  const EvasionResult r = e.Filter(Pose2D{}, Twist2D{}, Twist2D{}, {overtaker}, kLimits, nullptr, false);
  ASSERT_TRUE(r.threatened);
  EXPECT_EQ(r.threat_mover, 1);
  ASSERT_TRUE(r.evading);
  EXPECT_GE(r.command.vx, 0.0) << "backing into the overtaker";
  EXPECT_LT(r.chosen.robot_closing, EvasionConfig{}.blame_speed);
  EXPECT_GE(r.chosen.touch_time, r.planned.touch_time + EvasionConfig{}.min_gain);
}

TEST(Evasion, AStandingRobotMetHeadOnBacksOrTurnsNeverWalksIn) {
  const Evasion e = Filter();
  const Mover walker = Person(1.8, 0.0, -0.7, 0.0);
  const EvasionResult r = e.Filter(Pose2D{}, Twist2D{}, Twist2D{}, {walker}, kLimits, nullptr, false);
  ASSERT_TRUE(r.threatened);
  ASSERT_TRUE(r.evading);
  EXPECT_LE(r.command.vx, 0.0) << "walking into the pedestrian";
  EXPECT_LT(r.chosen.robot_closing, EvasionConfig{}.blame_speed);
  // The escape's rollout, recomputed, is what the filter reported.
  const EvasionRollout again = e.Rollout(Pose2D{}, Twist2D{}, r.command, {walker}, 0.3, nullptr);
  EXPECT_EQ(again.touch_time, r.chosen.touch_time);
  EXPECT_EQ(again.min_gap, r.chosen.min_gap);
}

TEST(Evasion, AWallBehindRulesOutBacking) {
  // Lethal cells 0.4 m behind the robot (x in [-0.5, -0.4]), 5 cm cells.
  GridGeometry g;
  g.resolution = 0.05;
  g.origin_x = -3.0;
  g.origin_y = -3.0;
  g.width = 120;
  g.height = 120;
  CostGrid grid(g, cost::kFree);
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) {
      const double x = g.CellCenterX(i);
      if (x > -0.5 && x < -0.4) grid.At(Cell{i, j}) = cost::kLethal;
    }
  }
  const Evasion e = Filter();
  const Mover walker = Person(1.8, 0.0, -0.7, 0.0);
  const EvasionRollout back = e.Rollout(Pose2D{}, Twist2D{}, Twist2D{-0.2, 0.0, 0.0}, {walker}, 0.3, &grid);
  EXPECT_FALSE(back.valid);
  const EvasionResult r = e.Filter(Pose2D{}, Twist2D{}, Twist2D{}, {walker}, kLimits, &grid, false);
  ASSERT_TRUE(r.threatened);
  if (r.evading) {
    EXPECT_TRUE(r.chosen.valid);
    EXPECT_TRUE(e.Rollout(Pose2D{}, Twist2D{}, r.command, {walker}, 0.3, &grid).valid);
  }
}

TEST(Evasion, AWalkingRobotIsLeftToStopInTimeUnlessAlreadyEscaping) {
  // Walking at 0.2 m/s with a faster walker 1.2 m behind on the same line.
  const Evasion e = Filter();
  const Mover overtaker = Person(-1.2, 0.0, 0.8, 0.0);
  const Twist2D walking{0.2, 0.0, 0.0};
  const EvasionResult r = e.Filter(Pose2D{}, walking, walking, {overtaker}, kLimits, nullptr, false);
  EXPECT_TRUE(r.threatened);
  EXPECT_FALSE(r.evading);
  EXPECT_EQ(r.command.vx, 0.2);
  const EvasionResult escaping = e.Filter(Pose2D{}, walking, walking, {overtaker}, kLimits, nullptr, true);
  EXPECT_TRUE(escaping.evading);
  EXPECT_GT(escaping.command.vx, 0.2);
  // Met head-on while walking, every escape still closes on the walker: none is taken.
  const EvasionResult head_on = e.Filter(Pose2D{}, Twist2D{0.4, 0.0, 0.0}, Twist2D{0.4, 0.0, 0.0},
                                         {Person(1.8, 0.0, -0.7, 0.0)}, kLimits, nullptr, true);
  EXPECT_TRUE(head_on.threatened);
  EXPECT_FALSE(head_on.evading);
}

TEST(Evasion, ACommandThatAlreadyEscapesIsKept) {
  // Standing, commanded at full speed, with someone crossing 2.2 m to the right whose track
  // reaches where the robot stands: walking on clears them (smallest gap about 0.28 m).
  const Evasion e = Filter();
  const Mover crosser = Person(0.0, -2.2, 0.0, 0.8);
  const Twist2D command{0.5, 0.0, 0.0};
  const EvasionResult r = e.Filter(Pose2D{}, Twist2D{}, command, {crosser}, kLimits, nullptr, false);
  ASSERT_TRUE(r.threatened);
  EXPECT_FALSE(r.evading);
  EXPECT_EQ(r.command.vx, 0.5);
  EXPECT_EQ(r.planned.contact_time, std::numeric_limits<double>::infinity());
  EXPECT_GT(r.planned.min_gap, EvasionConfig{}.safe_gap);
}

}  // namespace
}  // namespace bipednav::planning
