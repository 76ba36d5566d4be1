// The passing decision on analytic encounters. The robot starts at the origin and its route runs
// along +x; the default config gives R = 0.3 + 0.25 + 0.5 = 1.05 m for a 0.25 m pedestrian.
// Expected zones, times and speed limits are worked out by hand from the encounter geometry;
// closed-loop checks walk a point robot at the decided speed (re-deciding every 0.1 s, with the
// acceleration limit) and measure the separation by brute force.
#include <gtest/gtest.h>

#include <cmath>

#include "nav/planning/passing/passing_decision.hpp"

namespace bipednav::planning {
namespace {

constexpr double kR = 1.05;  // robot_radius + pedestrian radius + stand_off

Mover Pedestrian(double x, double y, double vx, double vy, int id = 1) {
  return Mover{id, Eigen::Vector2d(x, y), Eigen::Vector2d(vx, vy), 0.25, 0.25};
}

std::vector<Eigen::Vector2d> RouteFrom(double x) { return {Eigen::Vector2d(x, 0.0), Eigen::Vector2d(12.0, 0.0)}; }

PassingDecider Decider() { return PassingDecider::Create(PassingConfig{}).value(); }

struct Walk {
  double min_separation = 1e9;  // m between centres
  double robot_x_when_mover_crossed = -1.0;  // robot position when the mover crossed y = 0
  double mover_y_when_robot_crossed = 0.0;   // mover y when the robot reached the mover's x
  double time_to_x10 = -1.0;
};

// Point robot on the x axis: speed follows the decision's limit, accelerating at most 0.3 m/s².
Walk ClosedLoop(Mover m, double v0) {
  PassingDecider d = Decider();
  Walk w;
  double x = 0.0, v = v0;
  const double dt = 0.1;
  const double mx = m.position.x();
  for (double t = 0.0; t < 40.0; t += dt) {
    const PassingResult r = d.Decide(RouteFrom(x), v, {m});
    v = std::min(r.speed_limit, v + 0.3 * dt);
    const double old_x = x, old_my = m.position.y();
    for (int i = 0; i < 10; ++i) {  // fine sub-steps for the separation
      x += v * dt / 10;
      m.position += m.velocity * dt / 10;
      w.min_separation = std::min(w.min_separation, (m.position - Eigen::Vector2d(x, 0.0)).norm());
    }
    if (old_my < 0.0 && m.position.y() >= 0.0) w.robot_x_when_mover_crossed = x;
    if (old_x < mx && x >= mx) w.mover_y_when_robot_crossed = m.position.y();
    if (w.time_to_x10 < 0.0 && x >= 10.0) w.time_to_x10 = t + dt;
  }
  return w;
}

TEST(PassingDecision, TimeToTravelMatchesConstantAcceleration) {
  EXPECT_NEAR(TimeToTravel(0.1, 0.0, 0.5, 0.3), std::sqrt(2 * 0.1 / 0.3), 1e-12);  // never reaches 0.5
  // 0 -> 0.5 m/s takes 5/3 s over 5/12 m, the remaining 2.5833 m at 0.5 m/s.
  EXPECT_NEAR(TimeToTravel(3.0, 0.0, 0.5, 0.3), 5.0 / 3.0 + (3.0 - 5.0 / 12.0) / 0.5, 1e-12);
  EXPECT_NEAR(TimeToTravel(2.0, 0.5, 0.5, 0.3), 4.0, 1e-12);
  EXPECT_EQ(TimeToTravel(0.0, 0.0, 0.5, 0.3), 0.0);
}

TEST(PassingDecision, ConflictZoneOfAPerpendicularCrossing) {
  // Track x = 3.02 crossing the route; route points within R of the track: s in [1.97, 4.07],
  // sampled every 0.05 m from 0: [2.0, 4.05]. The pedestrian (y0 = -2, 0.5 m/s) is within R of
  // the sample s = 3.0 (0.02 m off the track) from (2 - sqrt(R² - 0.02²)) / 0.5 to
  // (2 + sqrt(R² - 0.02²)) / 0.5.
  const ConflictZone z = FindConflictZone(RouteFrom(0.0), Pedestrian(3.02, -2.0, 0.0, 0.5), kR, 0.05, 6.0);
  ASSERT_TRUE(z.exists);
  EXPECT_NEAR(z.s_in, 2.0, 1e-9);
  EXPECT_NEAR(z.s_out, 4.05, 1e-9);
  const double half = std::sqrt(kR * kR - 0.02 * 0.02);
  EXPECT_NEAR(z.t_in, (2.0 - half) / 0.5, 1e-9);
  EXPECT_NEAR(z.t_out, (2.0 + half) / 0.5, 1e-9);
  EXPECT_FALSE(FindConflictZone(RouteFrom(0.0), Pedestrian(3.0, 3.0, 0.0, 0.5), kR, 0.05, 6.0).exists);  // walks away
  EXPECT_FALSE(FindConflictZone(RouteFrom(0.0), Pedestrian(8.0, -2.0, 0.0, 0.5), kR, 0.05, 6.0).exists);  // beyond lookahead
}

TEST(PassingDecision, CrossingAheadPassesInFront) {
  // Track x = 1.52, pedestrian 3.2 m off at 0.3 m/s: it enters the zone at
  // (3.2 - sqrt(R² - 0.02²)) / 0.3 = 7.17 s; the robot at 0.5 m/s leaves it (s_out = 2.55) at
  // 5.1 s, 2.07 s earlier than that (time_margin 1 s): front, no speed limit.
  PassingDecider d = Decider();
  const PassingResult r = d.Decide(RouteFrom(0.0), 0.5, {Pedestrian(1.52, -3.2, 0.0, 0.3)});
  ASSERT_EQ(r.decisions.size(), 1u);
  EXPECT_EQ(r.decisions[0].mode, PassingMode::kPassFront);
  EXPECT_DOUBLE_EQ(r.speed_limit, 0.5);
  EXPECT_FALSE(r.yielding);
  const Walk w = ClosedLoop(Pedestrian(1.52, -3.2, 0.0, 0.3), 0.5);
  EXPECT_GE(w.min_separation, kR - 0.05);   // the robot was gone before the pedestrian came
  EXPECT_LT(w.mover_y_when_robot_crossed, -1.0);  // in front of the pedestrian
  EXPECT_NEAR(w.time_to_x10, 20.0, 0.11);   // never slowed
}

TEST(PassingDecision, CrossingBehindSlowsToArriveAsThePedestrianLeaves) {
  // Track x = 3.02 at 0.5 m/s from y0 = -2 (zone of ConflictZoneOfAPerpendicularCrossing): it
  // enters at 1.90 s, the robot would leave at 8.1 s: behind. Limit s_in / T_out' = 2.0 / 5.5,
  // T_out' when it is behind_gap clear: R' = 0.3 + 0.25 + 0.2 beyond the route (at s = 3.0).
  PassingDecider d = Decider();
  const PassingResult r = d.Decide(RouteFrom(0.0), 0.5, {Pedestrian(3.02, -2.0, 0.0, 0.5)});
  EXPECT_EQ(r.decisions[0].mode, PassingMode::kPassBehind);
  const double t_out = (2.0 + std::sqrt(0.75 * 0.75 - 0.02 * 0.02)) / 0.5;
  EXPECT_NEAR(r.speed_limit, 2.0 / t_out, 1e-9);
  EXPECT_TRUE(r.yielding);
  const Walk w = ClosedLoop(Pedestrian(3.02, -2.0, 0.0, 0.5), 0.5);
  EXPECT_GE(w.min_separation, 0.55 + 0.3);      // never within 0.3 m of the stand-off's edge
  EXPECT_GT(w.mover_y_when_robot_crossed, 1.0);  // it crossed behind the pedestrian
  EXPECT_LT(w.robot_x_when_mover_crossed, 2.0);  // and stood clear of the track meanwhile
  EXPECT_LT(w.time_to_x10, 26.0);                // a delay, not a stop-and-go saga
}

TEST(PassingDecision, CrossingCloseAheadYieldsAtTheStandOff) {
  // Track x = 1.2: the zone starts at s_in = 1.2 - R = 0.15; the pedestrian (1.5 m off, 0.5 m/s)
  // is behind_gap clear at (1.5 + 0.75) / 0.5 = 4.5 s: 0.15 / 4.5 = 0.03 m/s < creep_speed: yield.
  PassingDecider d = Decider();
  const PassingResult r = d.Decide(RouteFrom(0.0), 0.0, {Pedestrian(1.2, -1.5, 0.0, 0.5)});
  EXPECT_EQ(r.decisions[0].mode, PassingMode::kYield);
  EXPECT_EQ(r.speed_limit, 0.0);
  const Walk w = ClosedLoop(Pedestrian(1.2, -1.5, 0.0, 0.5), 0.0);
  EXPECT_GE(w.min_separation, kR - 0.1);
  EXPECT_GT(w.mover_y_when_robot_crossed, 0.5);
}

TEST(PassingDecision, HeadOnOvertakingAndStandingAreLeftToLateralAvoidance) {
  PassingDecider d = Decider();
  const PassingResult r = d.Decide(RouteFrom(0.0), 0.5,
                                   {Pedestrian(6.0, 0.0, -0.5, 0.0, 1),    // head-on
                                    Pedestrian(2.0, 0.1, 0.2, 0.0, 2),     // slower walker ahead
                                    Pedestrian(2.0, 0.0, 0.0, 0.0, 3),     // standing in the route
                                    Pedestrian(-1.5, 0.3, 0.9, 0.05, 4)}); // overtaking the robot
  ASSERT_EQ(r.decisions.size(), 4u);
  for (const MoverDecision& m : r.decisions) EXPECT_EQ(m.mode, PassingMode::kPassSide) << m.id;
  EXPECT_DOUBLE_EQ(r.speed_limit, 0.5);
  EXPECT_FALSE(r.yielding);
}

TEST(PassingDecision, NoConflictIsClear) {
  PassingDecider d = Decider();
  const PassingResult r = d.Decide(RouteFrom(0.0), 0.5,
                                   {Pedestrian(3.0, 2.0, 0.0, 0.5, 1),      // walking away from the route
                                    Pedestrian(3.0, -9.0, 0.0, 0.5, 2)});   // conflict in 16 s > ttc 8 s
  EXPECT_EQ(r.decisions[0].mode, PassingMode::kClear);
  EXPECT_EQ(r.decisions[1].mode, PassingMode::kClear);
  EXPECT_DOUBLE_EQ(r.speed_limit, 0.5);
}

TEST(PassingDecision, RobotInsideTheZoneWaitsOnlyIfThePedestrianMissesIt) {
  PassingDecider d = Decider();
  // Track x = 0.8 passes 0.8 - 0.55 = 0.25 m clear of a standing robot: wait.
  EXPECT_EQ(d.Decide(RouteFrom(0.0), 0.2, {Pedestrian(0.8, -0.5, 0.0, 0.5)}).decisions[0].mode, PassingMode::kYield);
  d.Reset();
  // Track x = 0.3 runs through the robot: standing still is a collision; keep going.
  EXPECT_EQ(d.Decide(RouteFrom(0.0), 0.2, {Pedestrian(0.3, -0.5, 0.0, 0.5)}).decisions[0].mode, PassingMode::kPassFront);
}

// A pedestrian on track x = 1.52 whose zone entry is `slack` seconds after the robot's exit plus
// time_margin (robot at 0.5 m/s: exit at s_out / 0.5 with s_out = 2.55).
Mover AtSlack(double slack) {
  const double need = 2.55 / 0.5 + 1.0;
  const double half = std::sqrt(kR * kR - 0.02 * 0.02);  // at the sample s = 1.5
  return Pedestrian(1.52, -(half + 0.3 * (need + slack)), 0.0, 0.3);
}

TEST(PassingDecision, HysteresisKeepsTheChoiceNearTheBoundary) {
  PassingDecider d = Decider();  // hysteresis 0.5 s
  auto mode = [&](double slack) { return d.Decide(RouteFrom(0.0), 0.5, {AtSlack(slack)}).decisions[0].mode; };
  EXPECT_EQ(mode(0.2), PassingMode::kPassFront);
  EXPECT_EQ(mode(-0.2), PassingMode::kPassFront);  // within the hysteresis: keeps front
  EXPECT_EQ(mode(0.1), PassingMode::kPassFront);
  EXPECT_NE(mode(-0.7), PassingMode::kPassFront);  // beyond it: behind
  EXPECT_NE(mode(0.2), PassingMode::kPassFront);   // no flip back on a small gain
  EXPECT_NE(mode(0.4), PassingMode::kPassFront);
  EXPECT_EQ(mode(0.7), PassingMode::kPassFront);   // a clear gain turns it
  d.Reset();
  EXPECT_NE(mode(-0.2), PassingMode::kPassFront);  // without history the plain rule applies
}

TEST(PassingDecision, SlowingForOneMoverRechecksTheOthers) {
  // A yield for a close crossing (track x = 1.2) makes a front pass of a farther one (track
  // x = 1.52, AtSlack(0.2)) impossible: it is re-decided as behind or yield.
  PassingDecider d = Decider();
  const PassingResult r = d.Decide(RouteFrom(0.0), 0.5, {Pedestrian(1.2, -1.5, 0.0, 0.5, 1), [] {
                                                           Mover m = AtSlack(0.2);
                                                           m.id = 2;
                                                           return m;
                                                         }()});
  EXPECT_EQ(r.decisions[0].mode, PassingMode::kYield);
  EXPECT_NE(r.decisions[1].mode, PassingMode::kPassFront);
  EXPECT_EQ(r.speed_limit, 0.0);
}

TEST(PassingDecision, AShortFirstRouteSegmentDoesNotMakeAHeadOnMoverCrossing) {
  // The route starts at the robot, 3 cm off the path, with a sideways first segment (+y) to the
  // nearest path point: the head-on pedestrian is still head-on (the zone's chord runs along x).
  const std::vector<Eigen::Vector2d> route{{0.0, 0.0}, {0.0, 0.03}, {12.0, 0.03}};
  const Mover m = Pedestrian(4.0, 0.0, -0.8, 0.0);
  const ConflictZone z = FindConflictZone(route, m, kR, 0.05, 5.0);
  ASSERT_TRUE(z.exists);
  EXPECT_GT(std::abs(z.route_direction.x()), 0.999);
  PassingDecider d = Decider();
  EXPECT_EQ(d.Decide(route, 0.5, {m}).decisions[0].mode, PassingMode::kPassSide);
}

TEST(PassingDecision, RobotInsideMeansTheRobotsOwnPositionIsOccupiedNow) {
  // Head-on 2 m ahead: the zone starts at s = 0 (the robot's point is reached at (2 - R) / 0.8 s)
  // and is occupied now further on (T_in = 0), but the robot is not within R of it.
  const ConflictZone ahead = FindConflictZone(RouteFrom(0.0), Pedestrian(2.0, 0.05, -0.8, 0.0), kR, 0.05, 5.0);
  ASSERT_TRUE(ahead.exists);
  EXPECT_EQ(ahead.s_in, 0.0);
  EXPECT_EQ(ahead.t_in, 0.0);
  EXPECT_FALSE(ahead.robot_inside);
  // |(0.8, -0.5)| = 0.94 < R: inside.
  EXPECT_TRUE(FindConflictZone(RouteFrom(0.0), Pedestrian(0.8, -0.5, 0.0, 0.5), kR, 0.05, 5.0).robot_inside);
}

TEST(PassingDecision, RejectsBadConfig) {
  PassingConfig c;
  c.stand_off = -1.0;
  EXPECT_FALSE(PassingDecider::Create(c));
  c = PassingConfig{};
  c.creep_speed = 1.0;
  EXPECT_FALSE(PassingDecider::Create(c));
  c = PassingConfig{};
  c.ttc_threshold = 0.0;
  EXPECT_FALSE(PassingDecider::Create(c));
}

}  // namespace
}  // namespace bipednav::planning
