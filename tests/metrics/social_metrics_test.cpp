// Social metrics and the collision fault split against hand-computed encounters.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/safety/social_metrics.hpp"

namespace bipednav::sim {
namespace {

Obstacle Pedestrian(double x, double y) {
  Obstacle o;
  o.xy = {x, y};
  o.radius = 0.25;
  o.height = 1.7;
  o.motion = ObstacleMotion{{{x, y}, {x + 1.0, y}}, 0.5, 0.0, MotionMode::kOnce};
  return o;
}

ObstacleState At(double x, double y, double vx = 0.0, double vy = 0.0) { return ObstacleState{true, x, y, 0.0, vx, vy}; }

TEST(TimeToCollision, HeadOnAndMisses) {
  // 3 m apart, closing at 1 m/s, contact at 0.55 m: (3 - 0.55) / 1.
  EXPECT_NEAR(TimeToCollision({3.0, 0.0}, {-1.0, 0.0}, 0.55), 2.45, 1e-12);
  // Offset 0.5 m < 0.55: contact when the x gap is sqrt(0.55² - 0.5²).
  EXPECT_NEAR(TimeToCollision({3.0, 0.5}, {-1.0, 0.0}, 0.55), 3.0 - std::sqrt(0.55 * 0.55 - 0.25), 1e-12);
  EXPECT_TRUE(std::isinf(TimeToCollision({3.0, 0.6}, {-1.0, 0.0}, 0.55)));  // passes 5 cm clear
  EXPECT_TRUE(std::isinf(TimeToCollision({3.0, 0.0}, {1.0, 0.0}, 0.55)));   // moving apart
  EXPECT_TRUE(std::isinf(TimeToCollision({3.0, 0.0}, {0.0, 0.0}, 0.55)));   // no relative motion
  EXPECT_EQ(TimeToCollision({0.5, 0.0}, {1.0, 0.0}, 0.55), 0.0);            // already touching
}

TEST(SocialMetrics, ProxemicTimesDistanceAndStoppedTime) {
  Scenario s;
  s.obstacles = {Pedestrian(0.0, 0.0)};
  Obstacle pillar;  // static obstacles are not pedestrians
  pillar.radius = 0.2;
  pillar.height = 1.0;
  pillar.xy = {0.3, 0.0};
  s.obstacles.push_back(pillar);
  SocialMetricsMonitor m(s, 0.3);
  // The robot walks along y = 0 at 1 m/s from x = -3 to x = -0.6 (surface distance
  // |x| - 0.55), sampled every 0.01 s, then stands 1 s at x = -0.6.
  const double dt = 0.01;
  int n = 0;
  for (double x = -3.0; x < -0.6 - 1e-9; x += dt) {
    m.Sample(dt, {x, 0.0}, {1.0, 0.0}, {At(0.0, 0.0), At(0.3, 0.0)});
    ++n;
  }
  for (int i = 0; i < 100; ++i) m.Sample(dt, {-0.6, 0.0}, {0.0, 0.0}, {At(0.0, 0.0), At(0.3, 0.0)});
  const PedestrianMetrics& p = m.metrics();
  EXPECT_EQ(p.count, 1);
  EXPECT_NEAR(p.min_distance_m, 0.05, 1e-9);
  // Personal space (d < 1.2 m ⇔ x > -1.75): x = -1.74 … -0.61 while walking (114 samples), plus
  // the 1 s standing; intimate (d < 0.45 ⇔ x > -1.0): x = -0.99 … -0.61 (39 samples) plus 1 s.
  EXPECT_NEAR(p.time_in_personal_space_s, 1.14 + 1.0, 0.011);
  EXPECT_NEAR(p.time_in_intimate_space_s, 0.39 + 1.0, 0.011);
  EXPECT_NEAR(p.time_stopped_s, 1.0, 1e-9);
  // First sample: 3 m apart closing at 1 m/s: TTC 2.45 s, decreasing to 0.05 s at x = -0.6.
  EXPECT_NEAR(p.min_time_to_collision_s, 0.06, 0.011);
  EXPECT_GT(n, 200);
}

TEST(SocialMetrics, NoPedestriansLeavesInfinities) {
  Scenario s;
  SocialMetricsMonitor m(s, 0.3);
  m.Sample(0.1, {0.0, 0.0}, {0.0, 0.0}, {});
  EXPECT_EQ(m.metrics().count, 0);
  EXPECT_TRUE(std::isinf(m.metrics().min_distance_m));
  EXPECT_TRUE(std::isinf(m.metrics().min_time_to_collision_s));
  EXPECT_EQ(m.metrics().time_in_personal_space_s, 0.0);
  EXPECT_NEAR(m.metrics().time_stopped_s, 0.1, 1e-12);
}

TEST(ContactFault, RobotWalkingIntoAPedestrianIsAtFault) {
  Scenario s;
  s.obstacles = {Pedestrian(1.0, 0.0)};
  const std::vector<ObstacleState> states = {At(1.0, 0.0, -0.5, 0.0)};
  EXPECT_EQ(ContactFault(s, states, {0.45, 0.0}, {0.3, 0.0}), Fault::kRobot);     // walking at it
  EXPECT_EQ(ContactFault(s, states, {0.45, 0.0}, {0.0, 0.0}), Fault::kObstacle);  // standing: it walked in
  EXPECT_EQ(ContactFault(s, states, {0.45, 0.0}, {-0.1, 0.0}), Fault::kObstacle); // backing away
  EXPECT_EQ(ContactFault(s, states, {0.45, 0.0}, {0.0, 0.4}), Fault::kObstacle);  // passing sideways
  // Approaching at 45°: closing speed 0.4 cos 45° = 0.28 m/s.
  EXPECT_EQ(ContactFault(s, states, {1.0 - 0.4, -0.4}, {0.0, 0.4}), Fault::kRobot);
}

TEST(ContactFault, NearestOfBoxesAndWalls) {
  Scenario s;
  Obstacle box;
  box.shape = ObstacleShape::kBox;
  box.xy = {2.0, 0.0};
  box.size = {1.0, 4.0};
  box.height = 1.0;
  box.yaw = 0.0;
  s.obstacles = {box};
  s.walls = Walls{{-5.0, -1.0}, {5.0, 1.0}};
  const std::vector<ObstacleState> states = {At(2.0, 0.0)};
  // Robot at x = 1.2: the box face at x = 1.5 (0.3 m) is nearer than the walls (1 m).
  EXPECT_EQ(ContactFault(s, states, {1.2, 0.0}, {0.2, 0.0}), Fault::kRobot);
  EXPECT_EQ(ContactFault(s, states, {1.2, 0.0}, {-0.2, 0.0}), Fault::kObstacle);
  // Near the wall y = 1 (0.1 m away): moving up is into the wall, moving along it is not.
  EXPECT_EQ(ContactFault(s, states, {-3.0, 0.9}, {0.0, 0.1}), Fault::kRobot);
  EXPECT_EQ(ContactFault(s, states, {-3.0, 0.9}, {0.3, 0.0}), Fault::kObstacle);
}

}  // namespace
}  // namespace bipednav::sim
