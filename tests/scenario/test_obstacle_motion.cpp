// The obstacle motion schedule against hand-computed positions and velocities, for the three
// modes, the wait before `start`, and appear/vanish; plus finite-difference and continuity checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/scenario/obstacle_motion.hpp"

namespace bipednav::sim {
namespace {

constexpr double kTol = 1e-12;

// An L-shaped path: (0,0) -> (3,0) -> (3,4), 1 m/s, starting at t = 2 s. Polyline length 7 m;
// the closing segment (3,4) -> (0,0) of loop mode is 5 m long.
Obstacle LPath(MotionMode mode) {
  Obstacle o;
  o.shape = ObstacleShape::kCylinder;
  o.radius = 0.2;
  o.height = 1.0;
  o.motion = ObstacleMotion{{{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}}, 1.0, 2.0, mode};
  o.xy = o.motion->waypoints.front();
  return o;
}

void ExpectState(const Obstacle& o, double t, double x, double y, double vx, double vy) {
  const ObstacleState s = StateAt(o, t);
  EXPECT_NEAR(s.x, x, kTol) << "t = " << t;
  EXPECT_NEAR(s.y, y, kTol) << "t = " << t;
  EXPECT_NEAR(s.vx, vx, kTol) << "t = " << t;
  EXPECT_NEAR(s.vy, vy, kTol) << "t = " << t;
}

TEST(ObstacleMotion, OnceWaitsThenFollowsThePolylineAndStops) {
  const Obstacle o = LPath(MotionMode::kOnce);
  ExpectState(o, -1.0, 0, 0, 0, 0);
  ExpectState(o, 0.0, 0, 0, 0, 0);
  ExpectState(o, 1.999, 0, 0, 0, 0);  // waiting for start
  ExpectState(o, 2.0, 0, 0, 1, 0);    // sets off at start
  ExpectState(o, 3.5, 1.5, 0, 1, 0);
  ExpectState(o, 5.0, 3, 0, 0, 1);    // at the corner: already on the next segment
  ExpectState(o, 7.0, 3, 2, 0, 1);
  ExpectState(o, 8.75, 3, 3.75, 0, 1);
  ExpectState(o, 9.0, 3, 4, 0, 0);    // arrived
  ExpectState(o, 100.0, 3, 4, 0, 0);
}

TEST(ObstacleMotion, LoopDrivesTheClosingSegmentAndRepeats) {
  const Obstacle o = LPath(MotionMode::kLoop);
  ExpectState(o, 1.0, 0, 0, 0, 0);
  ExpectState(o, 3.5, 1.5, 0, 1, 0);
  ExpectState(o, 9.0, 3, 4, -0.6, -0.8);    // start of the closing segment (-3, -4)/5
  ExpectState(o, 11.5, 1.5, 2, -0.6, -0.8);
  ExpectState(o, 14.0, 0, 0, 1, 0);          // one period (12 s) later: back at the start
  ExpectState(o, 2.0 + 3 * 12.0 + 1.0, 1, 0, 1, 0);
  ExpectState(o, 2.0 + 5 * 12.0 + 3.5, 3, 0.5, 0, 1);
  ExpectState(o, 2.0 + 5 * 12.0 + 9.5, 1.5, 2, -0.6, -0.8);
}

TEST(ObstacleMotion, PingpongReversesAtBothEnds) {
  const Obstacle o = LPath(MotionMode::kPingpong);
  ExpectState(o, 0.0, 0, 0, 0, 0);
  ExpectState(o, 3.0, 1, 0, 1, 0);
  ExpectState(o, 8.0, 3, 3, 0, 1);
  ExpectState(o, 9.0, 3, 4, 0, -1);   // at the far end: already moving back
  ExpectState(o, 10.0, 3, 3, 0, -1);
  ExpectState(o, 13.0, 3, 0, -1, 0);  // back at the corner, now on the first segment
  ExpectState(o, 14.5, 1.5, 0, -1, 0);
  ExpectState(o, 16.0, 0, 0, 1, 0);   // one period (14 s): at the start, moving out again
  ExpectState(o, 2.0 + 14.0 * 2 + 6.5, 3, 3.5, 0, 1);   // two periods on, going out
  ExpectState(o, 2.0 + 14.0 * 2 + 7.5, 3, 3.5, 0, -1);  // and coming back
}

TEST(ObstacleMotion, SlowerSpeedScalesTime) {
  Obstacle o = LPath(MotionMode::kPingpong);
  o.motion->speed = 0.5;
  o.motion->start = 0.0;
  ExpectState(o, 4.0, 2, 0, 0.5, 0);
  ExpectState(o, 8.0, 3, 1, 0, 0.5);
  ExpectState(o, 16.0, 3, 3, 0, -0.5);  // 8 m of arc: 7 out, 1 back
}

TEST(ObstacleMotion, AppearAndVanishSetPresence) {
  Obstacle o = LPath(MotionMode::kOnce);
  o.appear = 1.0;
  o.vanish = 5.0;
  EXPECT_FALSE(StateAt(o, 0.5).present);
  EXPECT_TRUE(StateAt(o, 1.0).present);
  EXPECT_TRUE(StateAt(o, 4.999).present);
  EXPECT_FALSE(StateAt(o, 5.0).present);
  EXPECT_FALSE(StateAt(o, 50.0).present);
  ExpectState(o, 6.0, 3, 1, 0, 1);  // the schedule runs on while absent
}

TEST(ObstacleMotion, StaticObstacleRestsAtItsPositionWithItsYaw) {
  Obstacle o;
  o.shape = ObstacleShape::kBox;
  o.xy = {2.0, -1.0};
  o.size = {1.0, 0.5};
  o.height = 1.0;
  o.yaw = 0.7;
  for (double t : {0.0, 3.0, 1e6}) {
    const ObstacleState s = StateAt(o, t);
    EXPECT_TRUE(s.present);
    ExpectState(o, t, 2.0, -1.0, 0, 0);
    EXPECT_EQ(s.yaw, 0.7);
  }
}

TEST(ObstacleMotion, SingleWaypointAndZeroLengthSegments) {
  Obstacle single = LPath(MotionMode::kLoop);
  single.motion->waypoints = {{1.0, 2.0}};
  single.xy = {1.0, 2.0};
  ExpectState(single, 10.0, 1, 2, 0, 0);

  Obstacle dup = LPath(MotionMode::kOnce);
  dup.motion->waypoints = {{0.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}};
  dup.motion->start = 0.0;
  ExpectState(dup, 0.0, 0, 0, 1, 0);
  ExpectState(dup, 1.0, 1, 0, 1, 0);
  ExpectState(dup, 3.0, 2, 0, 0, 0);

  Obstacle dup_pp = dup;
  dup_pp.motion->mode = MotionMode::kPingpong;
  ExpectState(dup_pp, 3.0, 1, 0, -1, 0);
  ExpectState(dup_pp, 4.0, 0, 0, 1, 0);
}

TEST(ObstacleMotion, VelocityIsTheDerivativeOfPositionAndPathIsContinuous) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> time(0.0, 60.0);
  const double h = 1e-6;
  for (MotionMode mode : {MotionMode::kOnce, MotionMode::kLoop, MotionMode::kPingpong}) {
    Obstacle o = LPath(mode);
    o.motion->waypoints = {{0.0, 0.0}, {2.0, 1.0}, {-1.0, 3.0}, {0.5, -2.0}};
    o.motion->speed = 0.7;
    for (int i = 0; i < 2000; ++i) {
      const double t = time(rng);
      const ObstacleState a = StateAt(o, t - h);
      const ObstacleState b = StateAt(o, t + h);
      const ObstacleState m = StateAt(o, t);
      // Continuity: it never jumps farther than it can drive.
      EXPECT_LE(std::hypot(b.x - a.x, b.y - a.y), 0.7 * 2 * h + 1e-9);
      const double speed = std::hypot(m.vx, m.vy);
      EXPECT_TRUE(std::abs(speed - 0.7) < 1e-9 || speed == 0.0);
      // Away from corners (same velocity on both sides) the central difference matches.
      if (std::abs(a.vx - b.vx) < 1e-12 && std::abs(a.vy - b.vy) < 1e-12) {
        EXPECT_NEAR((b.x - a.x) / (2 * h), m.vx, 1e-6);
        EXPECT_NEAR((b.y - a.y) / (2 * h), m.vy, 1e-6);
      }
    }
  }
}

TEST(ObstacleMotion, IsDeterministic) {
  const Obstacle o = LPath(MotionMode::kPingpong);
  for (double t = 0.0; t < 40.0; t += 0.37) {
    const ObstacleState a = StateAt(o, t);
    const ObstacleState b = StateAt(o, t);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.vx, b.vx);
  }
}

}  // namespace
}  // namespace bipednav::sim
