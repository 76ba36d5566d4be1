// LOAM in the simulator (issue 4): the stand-in walker (with its gait sway) walks a scripted
// route through a paper world while the simulated VLP-16 feeds LidarOdometry; the estimate is
// compared with the simulator's ground truth: ATE RMSE and final drift as a share of the
// distance travelled. Also with a dynamic obstacle crossing the LiDAR's view.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "nav/navigator/pose_tracker.hpp"
#include "nav/odometry/lidar_odometry.hpp"
#include "sim/core/simulation.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/walker/standin_walker.hpp"
#include "sim/world/mujoco_messages.hpp"

namespace bipednav {
namespace {

struct Drift {
  double ate_rmse = 0.0;
  double final_drift_pct = 0.0;
  double distance = 0.0;
};

// Walks `seconds` of a scripted command profile (forward with gentle turns) and runs LOAM on
// every sweep, comparing the base pose with ground truth at each sweep's end.
Drift WalkAndLocalize(const std::string& scenario_path, double seconds) {
  sim::InstallMujocoMessageHandlers();
  auto scenario = sim::LoadScenario(scenario_path);
  EXPECT_TRUE(scenario.ok()) << (scenario.ok() ? "" : scenario.error());
  auto walker = sim::StandInWalker::Create(sim::StandInWalkerConfig{}, scenario->robot.start, 0.0);
  sim::SimulationConfig c;
  c.sensors.depth_front.enabled = c.sensors.depth_rear.enabled = false;
  auto sim = sim::Simulation::Create(*scenario, c, std::make_unique<sim::StandInWalker>(*walker));
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error());
  odometry::LidarOdometryConfig oc;
  oc.initial_base_in_odom = (*sim)->GroundTruth().base_in_world;
  auto loam = odometry::LidarOdometry::Create(oc);
  EXPECT_TRUE(loam.ok());
  Drift d;
  double sum_sq = 0.0, last_err = 0.0;
  int n = 0;
  Pose2D last_truth = ToPose2D((*sim)->GroundTruth().base_in_world);
  while ((*sim)->time() < seconds) {
    const double t = (*sim)->time();
    // 0.4 m/s with a slow left-right weave (yaw rate +-0.25 rad/s, period 8 s)
    const Twist2D cmd{0.4, 0.0, 0.25 * std::sin(2.0 * M_PI * t / 8.0)};
    sim::SensorOutput out = (*sim)->Step(cmd);
    if (!out.lidar) continue;
    const odometry::OdometryEstimate est = loam->Process(*out.lidar);
    const Pose2D truth = ToPose2D((*sim)->GroundTruth().base_in_world);  // sweep end = now
    d.distance += Distance(truth, last_truth);
    last_truth = truth;
    last_err = Distance(est.pose2d, truth);
    sum_sq += last_err * last_err;
    ++n;
  }
  d.ate_rmse = std::sqrt(sum_sq / std::max(n, 1));
  d.final_drift_pct = 100.0 * last_err / std::max(d.distance, 1e-9);
  EXPECT_TRUE((*sim)->warnings().empty());
  std::printf("%s: %.2f m walked, ATE RMSE %.4f m, final drift %.3f %%\n", scenario_path.c_str(), d.distance, d.ate_rmse,
              d.final_drift_pct);
  return d;
}

TEST(LoamInSim, PaperRoomDriftsUnderOnePercent) {
  // paper_hw_static: 10 m x 8 m room with two boxes; start (1, 4.3) heading +x.
  const Drift d = WalkAndLocalize("scenarios/paper_hw_static.yaml", 12.0);
  EXPECT_GT(d.distance, 4.0);
  EXPECT_LT(d.ate_rmse, 0.06) << "ATE RMSE " << d.ate_rmse << " m over " << d.distance << " m";
  EXPECT_LT(d.final_drift_pct, 1.0) << "final drift " << d.final_drift_pct << " %";
}

TEST(LoamInSim, DynamicObstacleCrossingTheViewDoesNotPullTheEstimate) {
  // paper_hw_dynamic: box B sets off at t = 6 s and crosses the robot's view.
  const Drift d = WalkAndLocalize("scenarios/paper_hw_dynamic.yaml", 12.0);
  EXPECT_GT(d.distance, 4.0);
  EXPECT_LT(d.ate_rmse, 0.06) << "ATE RMSE " << d.ate_rmse << " m over " << d.distance << " m";
  EXPECT_LT(d.final_drift_pct, 1.0) << "final drift " << d.final_drift_pct << " %";
}

}  // namespace
}  // namespace bipednav
