// Stand-in walker: velocity tracking within limits, exact planar integration, gait sway.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/walker/standin_walker.hpp"

namespace bipednav::sim {
namespace {

StandInWalker MakeWalker(const StandInWalkerConfig& c = {}, Pose2D start = {}) {
  auto w = StandInWalker::Create(c, start, 0.0);
  EXPECT_TRUE(w.ok());
  return *w;
}

TEST(StandInWalker, TracksAStepWithinAccelerationLimits) {
  StandInWalkerConfig c;
  StandInWalker w = MakeWalker(c);
  w.SetVelocityCommand(Twist2D{0.6, 0.0, 0.4}, 0.0);
  double last_vx = 0.0, last_wz = 0.0;
  const double dt = 0.01;
  for (int k = 1; k <= 500; ++k) {
    ASSERT_TRUE(w.Update(k * dt).ok);
    const Twist2D v = w.State().velocity;
    EXPECT_LE(std::abs(v.vx - last_vx) / dt, c.acc_lim_x + 1e-9);
    EXPECT_LE(std::abs(v.wz - last_wz) / dt, c.acc_lim_theta + 1e-9);
    last_vx = v.vx;
    last_wz = v.wz;
  }
  EXPECT_NEAR(w.State().velocity.vx, 0.6, 1e-6);
  EXPECT_NEAR(w.State().velocity.wz, 0.4, 1e-6);
}

TEST(StandInWalker, ClampsCommandsToLimitsAndIgnoresNaN) {
  StandInWalkerConfig c;
  StandInWalker w = MakeWalker(c);
  w.SetVelocityCommand(Twist2D{5.0, -3.0, 9.0}, 0.0);
  w.Update(10.0);
  EXPECT_NEAR(w.State().velocity.vx, c.max_vel_x, 1e-9);
  EXPECT_NEAR(w.State().velocity.vy, -c.max_vel_y, 1e-9);
  EXPECT_NEAR(w.State().velocity.wz, c.max_vel_theta, 1e-9);
  w.SetVelocityCommand(Twist2D{-5.0, 0.0, 0.0}, 10.0);
  w.Update(20.0);
  EXPECT_NEAR(w.State().velocity.vx, -c.max_vel_x_backwards, 1e-9);
  w.SetVelocityCommand(Twist2D{std::nan(""), 0.0, 0.0}, 20.0);
  w.Update(30.0);
  EXPECT_NEAR(w.State().velocity.vx, 0.0, 1e-9);
}

TEST(StandInWalker, IntegratesAConstantTwistOntoACircle) {
  StandInWalkerConfig c;
  c.time_constant = 1e-4;  // near-instant response
  c.acc_lim_x = c.acc_lim_theta = 1e6;
  StandInWalker w = MakeWalker(c);
  const double v = 0.5, om = 0.25;
  w.SetVelocityCommand(Twist2D{v, 0.0, om}, 0.0);
  const double t = 6.0;
  w.Update(t);
  const double r = v / om;
  EXPECT_NEAR(w.PlanarPose().x, r * std::sin(om * t), 2e-3);
  EXPECT_NEAR(w.PlanarPose().y, r * (1.0 - std::cos(om * t)), 2e-3);
  EXPECT_NEAR(w.PlanarPose().yaw, om * t, 2e-3);
}

TEST(StandInWalker, SwayAveragesOutOverAStride) {
  StandInWalkerConfig c;
  StandInWalker w = MakeWalker(c);
  w.SetVelocityCommand(Twist2D{0.5, 0.0, 0.0}, 0.0);
  w.Update(5.0);  // steady state
  const double cadence = w.Gait().Cadence(w.State().velocity);
  const double stride = 1.0 / cadence;
  const int n = 2000;
  double sum_lateral = 0.0, max_lateral = 0.0, sum_z = 0.0;
  for (int k = 1; k <= n; ++k) {
    w.Update(5.0 + stride * k / n);
    const BaseState s = w.State();
    const Pose2D p = w.PlanarPose();
    const double lateral = -std::sin(p.yaw) * (s.base_in_world.translation().x() - p.x) +
                           std::cos(p.yaw) * (s.base_in_world.translation().y() - p.y);
    sum_lateral += lateral;
    sum_z += s.base_in_world.translation().z();
    max_lateral = std::max(max_lateral, std::abs(lateral));
  }
  EXPECT_NEAR(max_lateral, c.gait.sway_amplitude, 2e-3);  // the base does sway by a few cm
  EXPECT_NEAR(sum_lateral / n, 0.0, 1e-3);                // and it averages out over a stride
  EXPECT_NEAR(sum_z / n, c.base_height, 1e-3);
}

TEST(StandInWalker, RejectsBadConfig) {
  StandInWalkerConfig c;
  c.max_vel_x = -1.0;
  EXPECT_FALSE(StandInWalker::Create(c, Pose2D{}, 0.0).ok());
  c = StandInWalkerConfig{};
  c.time_constant = std::nan("");
  EXPECT_FALSE(StandInWalker::Create(c, Pose2D{}, 0.0).ok());
  EXPECT_FALSE(StandInWalker::Create(StandInWalkerConfig{}, Pose2D{std::nan(""), 0, 0}, 0.0).ok());
}

}  // namespace
}  // namespace bipednav::sim
