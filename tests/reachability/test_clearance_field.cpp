// Which obstacles block a route for good (clearance_field.hpp's rules) and the field's values
// against analytic distances. Obstacles are value-initialised ({}): copying a default-initialised
// one makes GCC 12 warn (maybe-uninitialized, an error here) in the -O1 sanitizer build.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/reachability/clearance_field.hpp"

namespace bipednav::sim {
namespace {

Obstacle Mover(MotionMode mode, double vanish) {
  Obstacle o{};
  o.shape = ObstacleShape::kCylinder;
  o.radius = 0.25;
  o.height = 1.7;
  o.xy = {0.0, 0.0};
  o.vanish = vanish;
  o.motion = ObstacleMotion{{{0.0, 0.0}, {4.0, 0.0}}, 1.0, 2.0, mode};  // arrives at t = 6 s
  return o;
}

Scenario WithObstacles(std::vector<Obstacle> obstacles, double duration) {
  Scenario s;
  s.duration = duration;
  s.obstacles = std::move(obstacles);
  return s;
}

TEST(BlockingObstacles, StaticOnesAndMoversThatRestForGood) {
  Obstacle late_static{};
  late_static.shape = ObstacleShape::kBox;
  late_static.size = {1.0, 0.5};
  late_static.height = 1.0;
  late_static.xy = {1.0, 2.0};
  late_static.appear = 5.0;
  Obstacle never = late_static;
  never.appear = 30.0;  // after the run
  const Scenario s = WithObstacles({late_static, never, Mover(MotionMode::kOnce, INFINITY), Mover(MotionMode::kPingpong, INFINITY),
                                    Mover(MotionMode::kLoop, INFINITY), Mover(MotionMode::kOnce, 10.0)},
                                   20.0);
  const std::vector<PlacedObstacle> blocking = BlockingObstacles(s);
  ASSERT_EQ(blocking.size(), 2u);
  EXPECT_EQ(blocking[0].center, Eigen::Vector2d(1.0, 2.0));  // static, even though it appears late
  EXPECT_EQ(blocking[1].center, Eigen::Vector2d(4.0, 0.0));  // the once mover at its last waypoint
}

TEST(BlockingObstacles, AMoverArrivingAfterTheRunDoesNotBlock) {
  EXPECT_TRUE(BlockingObstacles(WithObstacles({Mover(MotionMode::kOnce, INFINITY)}, 5.9)).empty());
  EXPECT_EQ(BlockingObstacles(WithObstacles({Mover(MotionMode::kOnce, INFINITY)}, 6.1)).size(), 1u);
}

TEST(ClearanceField, DistancesToWallsAndShapes) {
  Obstacle c{};
  c.shape = ObstacleShape::kCylinder;
  c.radius = 0.5;
  Obstacle b{};
  b.shape = ObstacleShape::kBox;
  b.size = {2.0, 1.0};
  b.yaw = M_PI / 2;  // 1 m along x, 2 m along y
  const ClearanceField field(Walls{{0.0, 0.0}, {10.0, 6.0}}, {{c, {2.0, 3.0}}, {b, {7.0, 3.0}}});
  EXPECT_NEAR(field.At({2.0, 4.0}), 0.5, 1e-12);        // 1 m from the cylinder's centre
  EXPECT_NEAR(field.At({5.0, 3.0}), 1.5, 1e-12);        // box face at x = 6.5
  EXPECT_NEAR(field.At({7.0, 0.5}), 0.5, 1e-12);        // the wall y = 0 is nearer than the box (y = 2)
  EXPECT_NEAR(field.At({-1.0, 3.0}), -1.0, 1e-12);      // outside the walls
  EXPECT_EQ(field.At({2.0, 3.0}), 0.0);                 // inside the cylinder
  const ClearanceField empty(std::nullopt, {});
  EXPECT_TRUE(std::isinf(empty.At({1.0, 1.0})));
}

}  // namespace
}  // namespace bipednav::sim
