// A walk through the furnished room (a few metres, two turns, sway and bob, 1 cm range noise):
// trajectory error against the ray caster's ground truth.
#include <gtest/gtest.h>

#include "nav/odometry/trajectory_metrics.hpp"
#include "tests/odometry/test_util.hpp"

namespace bipednav::odometry {
namespace {

using namespace testing;

TEST(Sequence, RoomWalkDriftsWellUnderOnePercent) {
  WalkOptions w;
  w.start = Eigen::Vector3d(-1.0, -0.5, 0.0);
  w.speed = 0.4;
  w.yaw_rate = {{3.0, 0.0}, {6.0, 0.4}, {9.0, 0.0}, {12.0, -0.5}, {20.0, 0.0}};
  SweepOptions o;
  o.columns = 900;  // half resolution keeps the test fast; full resolution is tested elsewhere
  o.range_noise_sigma = 0.01;
  o.seed = 11;
  const RunResult r = RunSequence(Scene::FurnishedRoom(), WalkingBaseTrajectory(w), 120, o, LidarOdometryConfig{});
  ASSERT_EQ(r.estimates.size(), 120u);
  const auto m = ComputeTrajectoryMetrics(r.estimate_base, r.truth_base);
  ASSERT_TRUE(m.ok());
  int degenerate = 0;
  for (const auto& e : r.estimates) degenerate += e.degeneracy.degenerate;
  std::printf("room walk: %.2f m, ATE RMSE %.4f m, max %.4f m, final %.4f m = %.3f %%, yaw %.4f rad\n",
              m->distance_travelled_m, m->ate_rmse_m, m->max_error_m, m->final_error_m, m->final_drift_pct,
              m->final_yaw_error_rad);
  EXPECT_GT(m->distance_travelled_m, 4.0);
  EXPECT_LT(m->ate_rmse_m, 0.04);
  EXPECT_LT(m->final_drift_pct, 0.8);
  EXPECT_LT(m->final_yaw_error_rad, 0.02);
  EXPECT_EQ(degenerate, 0);
  // The 2-D pose is the base pose's x, y, yaw.
  EXPECT_NEAR(r.estimates.back().pose2d.x, r.estimate_base.back().translation().x(), 1e-12);
}

}  // namespace
}  // namespace bipednav::odometry
