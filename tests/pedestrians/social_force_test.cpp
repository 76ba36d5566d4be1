// The social-force model against its equations (Helbing & Molnár 1995): closed forms for special
// cases, the analytic gradient against finite differences of the potential, and the crowd's
// integration against the driving term's exact solution v(t) = v⁰ (1 − exp(−t/τ)).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/pedestrians/pedestrian_crowd.hpp"
#include "sim/pedestrians/social_force.hpp"

namespace bipednav::sim {
namespace {

const SocialForceParams kP;

TEST(SocialForce, SemiMinorAxisOfTheEllipse) {
  // A standing neighbour: b = |r|.
  EXPECT_NEAR(EllipseSemiMinorAxis({1.2, -0.5}, {0.0, 0.0}), 1.3, 1e-12);
  // r = (2, 0), step y = (1, 0): 2b = sqrt((2 + 1)² − 1²) = sqrt(8).
  EXPECT_NEAR(EllipseSemiMinorAxis({2.0, 0.0}, {1.0, 0.0}), std::sqrt(8.0) / 2.0, 1e-12);
  // Step across r: r = (0, 1), y = (1, 0): 2b = sqrt((1 + sqrt 2)² − 1).
  EXPECT_NEAR(EllipseSemiMinorAxis({0.0, 1.0}, {1.0, 0.0}), 0.5 * std::sqrt(std::pow(1.0 + std::sqrt(2.0), 2) - 1.0), 1e-12);
}

TEST(SocialForce, StandingNeighbourPushesRadiallyWithTheExponentialLaw) {
  const Eigen::Vector2d r(0.6, 0.8);  // |r| = 1
  const Eigen::Vector2d f = PedestrianRepulsion(r, Eigen::Vector2d::Zero(), 0.0, kP);
  const double expected = 2.1 / 0.3 * std::exp(-1.0 / 0.3);  // (V⁰/σ) e^{−|r|/σ}
  EXPECT_NEAR(f.norm(), expected, 1e-12);
  EXPECT_NEAR(f.normalized().dot(r), 1.0, 1e-12);
  // Bodies of radii summing to 0.5 m: measured from contact, e^{−(1 − 0.5)/σ}.
  EXPECT_NEAR(PedestrianRepulsion(r, Eigen::Vector2d::Zero(), 0.5, kP).norm(), 2.1 / 0.3 * std::exp(-0.5 / 0.3), 1e-12);
}

TEST(SocialForce, RepulsionIsMinusTheGradientOfThePotential) {
  const double h = 1e-6;
  const Eigen::Vector2d steps[] = {{0.0, 0.0}, {1.0, 0.0}, {-0.6, 0.9}, {0.2, -1.4}};
  const Eigen::Vector2d points[] = {{1.5, 0.3}, {-0.7, 1.1}, {0.4, -0.9}, {2.5, 2.0}};
  for (const Eigen::Vector2d& y : steps) {
    for (const Eigen::Vector2d& r : points) {
      Eigen::Vector2d fd;
      for (int k = 0; k < 2; ++k) {
        Eigen::Vector2d e = Eigen::Vector2d::Zero();
        e[k] = h;
        fd[k] = -(PedestrianPotential(r + e, y, 0.55, kP) - PedestrianPotential(r - e, y, 0.55, kP)) / (2 * h);
      }
      EXPECT_LT((PedestrianRepulsion(r, y, 0.55, kP) - fd).norm(), 1e-7 * (1.0 + fd.norm())) << r.transpose() << " / " << y.transpose();
    }
  }
}

TEST(SocialForce, OncomingNeighbourPushesHarderThanOneWalkingAway) {
  // β 1 m ahead of α; β walking towards α (its step y points at α: r − y shorter) is felt more.
  const Eigen::Vector2d r(-1.0, 0.0);  // r_α − r_β
  const double towards = PedestrianRepulsion(r, Eigen::Vector2d(-0.5, 0.0), 0.0, kP).norm();
  const double away = PedestrianRepulsion(r, Eigen::Vector2d(0.5, 0.0), 0.0, kP).norm();
  EXPECT_GT(towards, away);
}

TEST(SocialForce, BoundaryAndPerceptionAndDriving) {
  const Eigen::Vector2d f = BoundaryRepulsion({0.0, 0.3}, 0.0, kP);
  EXPECT_NEAR(f.y(), 10.0 / 0.2 * std::exp(-0.3 / 0.2), 1e-12);
  EXPECT_NEAR(BoundaryRepulsion({0.0, 0.5}, 0.25, kP).y(), 10.0 / 0.2 * std::exp(-0.25 / 0.2), 1e-12);
  EXPECT_NEAR(f.x(), 0.0, 1e-15);
  const Eigen::Vector2d e(1.0, 0.0);
  EXPECT_EQ(PerceptionWeight(e, {-1.0, 0.0}, kP), 1.0);  // source ahead (force points back)
  EXPECT_EQ(PerceptionWeight(e, {1.0, 0.0}, kP), 0.5);   // source behind
  EXPECT_EQ(PerceptionWeight(e, {-std::cos(1.6), std::sin(1.6)}, kP), 1.0);  // 92° off: inside 100°
  EXPECT_EQ(PerceptionWeight(e, {-std::cos(1.8), std::sin(1.8)}, kP), 0.5);  // 103° off: outside
  const Eigen::Vector2d d = DrivingForce({0.2, 0.1}, {0.0, 1.0}, 1.0, 0.5);
  EXPECT_NEAR(d.x(), -0.4, 1e-12);
  EXPECT_NEAR(d.y(), 1.8, 1e-12);
}

Scenario Lone(double fluctuation) {
  Scenario s;
  s.seed = 7;
  Obstacle o;
  o.xy = {0.0, 0.0};
  o.radius = 0.25;
  o.height = 1.7;
  o.social_force = SocialForceMotion{{20.0, 0.0}, 1.0, 0.0, 0.5, 0.0, fluctuation};
  s.obstacles = {o};
  return s;
}

TEST(PedestrianCrowd, FreeWalkerFollowsTheDrivingTermsSolution) {
  const Scenario s = Lone(0.0);
  PedestrianCrowd crowd(s, s.seed, 0.3);
  const Eigen::Vector2d far_robot(0.0, -100.0);
  const double dt = 0.001;
  crowd.Advance(0.0, far_robot, Eigen::Vector2d::Zero());
  for (int k = 1; k <= 1000; ++k) crowd.Advance(k * dt, far_robot, Eigen::Vector2d::Zero());
  // dv/dt = (v⁰ − v)/τ from rest: v(1) = 1 − e^{−2}, x(1) = t − τ (1 − e^{−t/τ}).
  EXPECT_NEAR(crowd.states()[0].vx, 1.0 - std::exp(-2.0), 1e-3);
  EXPECT_NEAR(crowd.states()[0].x, 1.0 - 0.5 * (1.0 - std::exp(-2.0)), 2e-3);
  EXPECT_NEAR(crowd.states()[0].y, 0.0, 1e-12);
}

TEST(PedestrianCrowd, StopsAtItsGoal) {
  Scenario s = Lone(0.0);
  s.obstacles[0].social_force->goal = {3.0, 0.0};
  PedestrianCrowd crowd(s, s.seed, 0.3);
  for (int k = 0; k <= 2000; ++k) crowd.Advance(k * 0.005, {0.0, -100.0}, Eigen::Vector2d::Zero());
  const ObstacleState& st = crowd.states()[0];
  EXPECT_NEAR(st.x, 3.0, 0.3);
  EXPECT_LT(std::hypot(st.vx, st.vy), 1e-3);
}

TEST(PedestrianCrowd, StepsAroundAStandingRobot) {
  const Scenario s = Lone(0.0);
  PedestrianCrowd crowd(s, s.seed, 0.3);
  const Eigen::Vector2d robot(5.0, 0.05);  // almost on its line
  double closest = 1e9;
  for (int k = 0; k <= 4000; ++k) {
    crowd.Advance(k * 0.005, robot, Eigen::Vector2d::Zero());
    closest = std::min(closest, (Eigen::Vector2d(crowd.states()[0].x, crowd.states()[0].y) - robot).norm());
  }
  EXPECT_GT(crowd.states()[0].x, 10.0);  // went past
  EXPECT_GT(closest, 0.55 + 0.1);        // around it with room to spare (bodies touch at 0.55 m)
}

TEST(PedestrianCrowd, SeededAndDeterministic) {
  const Scenario s = Lone(0.5);
  auto run = [&](std::uint64_t seed) {
    PedestrianCrowd crowd(s, seed, 0.3);
    for (int k = 0; k <= 1000; ++k) crowd.Advance(k * 0.005, {0.0, -100.0}, Eigen::Vector2d::Zero());
    return Eigen::Vector2d(crowd.states()[0].x, crowd.states()[0].y);
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(PedestrianCrowd, ScheduledObstaclesKeepTheirSchedule) {
  Scenario s = Lone(0.0);
  Obstacle w;
  w.radius = 0.25;
  w.height = 1.7;
  w.motion = ObstacleMotion{{{0.0, 3.0}, {10.0, 3.0}}, 0.5, 0.0, MotionMode::kOnce};
  w.xy = {0.0, 3.0};
  s.obstacles.push_back(w);
  PedestrianCrowd crowd(s, s.seed, 0.3);
  for (int k = 0; k <= 400; ++k) crowd.Advance(k * 0.005, {0.0, -100.0}, Eigen::Vector2d::Zero());
  EXPECT_NEAR(crowd.states()[1].x, StateAt(w, 2.0).x, 1e-12);
  EXPECT_NEAR(crowd.states()[1].vx, 0.5, 1e-12);
}

}  // namespace
}  // namespace bipednav::sim
