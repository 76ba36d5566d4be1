// Keeping to one side of head-on movers on a straight route along +x from the origin. With the
// default config a 0.25 m pedestrian needs 0.3 + 0.25 + 0.25 = 0.8 m of lateral separation.
#include <gtest/gtest.h>

#include <cmath>

#include "nav/planning/passing/head_on_offset.hpp"

namespace bipednav::planning {
namespace {

constexpr double kNeeded = 0.8;

std::vector<Eigen::Vector2d> Straight() { return {{0.0, 0.0}, {5.0, 0.0}}; }
Mover Person(double x, double y, double vx, double vy, int id = 1) {
  return Mover{id, Eigen::Vector2d(x, y), Eigen::Vector2d(vx, vy), 0.25, 0.25};
}
HeadOnOffset Offset() { return HeadOnOffset::Create(HeadOnOffsetConfig{}).value(); }
const auto kAllFree = [](const Eigen::Vector2d&) { return true; };

// The shifted route's lateral position at x (straight input route: y of the polyline at x).
double YAt(const std::vector<Eigen::Vector2d>& route, double x) {
  for (std::size_t k = 0; k + 1 < route.size(); ++k) {
    if (route[k].x() <= x && route[k + 1].x() >= x) {
      const double f = (x - route[k].x()) / std::max(1e-12, route[k + 1].x() - route[k].x());
      return route[k].y() + f * (route[k + 1].y() - route[k].y());
    }
  }
  return NAN;
}

TEST(HeadOnOffset, ProjectionOntoTheRoute) {
  const RouteProjection p = ProjectOntoRoute({{0.0, 0.0}, {2.0, 0.0}, {2.0, 3.0}}, Eigen::Vector2d(2.5, 1.0));
  EXPECT_NEAR(p.s, 3.0, 1e-12);
  EXPECT_NEAR(p.lateral, -0.5, 1e-12);  // right of the +y leg
  EXPECT_NEAR(p.tangent.y(), 1.0, 1e-12);
}

TEST(HeadOnOffset, PassesOnTheSideAwayFromTheMover) {
  HeadOnOffset o = Offset();
  // Slightly left of the line (e = +0.1): pass right at y* = 0.1 - 0.8.
  HeadOnShift s = o.Shift(Straight(), {Person(3.0, 0.1, -0.8, 0.0)}, kAllFree);
  EXPECT_EQ(s.side, PassSide::kRight);
  EXPECT_NEAR(s.lateral, 0.1 - kNeeded, 1e-12);
  EXPECT_NEAR(s.mover_s, 3.0, 1e-12);
  EXPECT_NEAR(YAt(s.route, 0.0), 0.0, 1e-12);                 // starts at the robot
  EXPECT_NEAR(YAt(s.route, 0.5), 0.5 * (0.1 - kNeeded), 1e-9);  // ramp over 1 m
  EXPECT_NEAR(YAt(s.route, 3.0), 0.1 - kNeeded, 1e-9);          // full shift where they meet
  EXPECT_NEAR(YAt(s.route, 4.5), 0.5 * (0.1 - kNeeded), 1e-9);  // back over 1 m after s_m + 1
  // Slightly right (e = -0.1): left.
  o.Reset();
  s = o.Shift(Straight(), {Person(3.0, -0.1, -0.8, 0.0)}, kAllFree);
  EXPECT_EQ(s.side, PassSide::kLeft);
  EXPECT_NEAR(s.lateral, -0.1 + kNeeded, 1e-12);
}

TEST(HeadOnOffset, KeepsItsSideWhenTheMoverDriftsAcrossTheLine) {
  HeadOnOffset o = Offset();
  EXPECT_EQ(o.Shift(Straight(), {Person(3.0, 0.1, -0.8, 0.0)}, kAllFree).side, PassSide::kRight);
  const HeadOnShift s = o.Shift(Straight(), {Person(2.9, -0.15, -0.8, 0.0)}, kAllFree);
  EXPECT_EQ(s.side, PassSide::kRight);  // no flip
  EXPECT_FALSE(s.wait);
  EXPECT_NEAR(s.lateral, -0.15 - kNeeded, 1e-12);
}

TEST(HeadOnOffset, TakesTheOtherSideWhenOneIsBlockedAndNoneWhenBoth) {
  HeadOnOffset o = Offset();
  const auto no_right = [](const Eigen::Vector2d& p) { return p.y() > -0.4; };
  EXPECT_EQ(o.Shift(Straight(), {Person(3.0, 0.1, -0.8, 0.0)}, no_right).side, PassSide::kLeft);
  o.Reset();
  const auto corridor = [](const Eigen::Vector2d& p) { return std::abs(p.y()) < 0.4; };
  const HeadOnShift s = o.Shift(Straight(), {Person(3.0, 0.1, -0.8, 0.0)}, corridor);
  EXPECT_EQ(s.side, PassSide::kNone);
  EXPECT_EQ(s.route, Straight());
}

TEST(HeadOnOffset, WaitsBesideTheRouteBeforeADoorway) {
  // A 1 m doorway at x in [2.5, 2.7] (|y| < 0.5 open): neither side is free past it. The right
  // side's first blocked sample is at s = 2.5 (the shifted point y = -0.7 meets the wall), so the
  // robot waits at s = 2.5 - 0.5 = 2.0, fully shifted (ramp min(1, 2.0) = 1).
  const auto door = [](const Eigen::Vector2d& p) { return !(p.x() >= 2.5 && p.x() <= 2.7 && std::abs(p.y()) >= 0.5); };
  HeadOnOffset o = Offset();
  const HeadOnShift s = o.Shift(Straight(), {Person(4.0, 0.1, -0.6, 0.0)}, door);
  EXPECT_EQ(s.side, PassSide::kRight);
  EXPECT_TRUE(s.wait);
  ASSERT_FALSE(s.route.empty());
  EXPECT_NEAR(s.route.back().x(), 2.0, 1e-9);
  EXPECT_NEAR(s.route.back().y(), 0.1 - kNeeded, 1e-9);
  for (const Eigen::Vector2d& p : s.route) EXPECT_TRUE(door(p));
  // With the doorway right in front (blocked at s = 0.75 < 0.5 + min_wait_distance): nothing.
  const auto near_door = [](const Eigen::Vector2d& p) { return !(p.x() >= 0.75 && p.x() <= 0.95 && std::abs(p.y()) >= 0.5); };
  o.Reset();
  EXPECT_EQ(o.Shift(Straight(), {Person(4.0, 0.1, -0.6, 0.0)}, near_door).side, PassSide::kNone);
}

TEST(HeadOnOffset, OnlyHeadOnMoversAheadAndNearTheLineShiftTheRoute) {
  HeadOnOffset o = Offset();
  const std::vector<Mover> others{Person(3.0, 1.0, -0.8, 0.0, 1),   // already 1 m to the side
                                  Person(3.0, 0.0, 0.0, 0.8, 2),    // crossing
                                  Person(3.0, 0.0, 0.4, 0.0, 3),    // walking ahead, same way
                                  Person(-1.0, 0.0, 0.8, 0.0, 4),   // behind
                                  Person(3.0, 0.0, -0.1, 0.0, 5)};  // slower than min_speed
  for (const Mover& m : others) EXPECT_EQ(o.Shift(Straight(), {m}, kAllFree).side, PassSide::kNone) << m.id;
  // Of two head-on movers the nearer one sets the shift.
  const HeadOnShift s = o.Shift(Straight(), {Person(4.0, -0.2, -0.8, 0.0, 6), Person(2.0, 0.2, -0.8, 0.0, 7)}, kAllFree);
  EXPECT_EQ(s.mover_id, 7);
  EXPECT_EQ(s.side, PassSide::kRight);
}

TEST(HeadOnOffset, RejectsBadConfig) {
  HeadOnOffsetConfig c;
  c.ramp = 0.0;
  EXPECT_FALSE(HeadOnOffset::Create(c));
  c = HeadOnOffsetConfig{};
  c.head_on_angle = 2.0;
  EXPECT_FALSE(HeadOnOffset::Create(c));
}

}  // namespace
}  // namespace bipednav::planning
