// LOAM in the simulator (issue 4): the stand-in walker (with its gait sway) walks a scripted
// route through a paper world while the simulated VLP-16 feeds LidarOdometry; the estimate is
// compared with the simulator's ground truth: ATE RMSE and final drift as a share of the
// distance travelled. Also with a dynamic obstacle crossing the LiDAR's view.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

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

using CommandProfile = std::function<Twist2D(double t)>;

// 0.4 m/s with a slow left-right weave (yaw rate +-0.25 rad/s, period 8 s)
Twist2D RoomWeave(double t) { return Twist2D{0.4, 0.0, 0.25 * std::sin(2.0 * M_PI * t / 8.0)}; }

// Walks `seconds` of a scripted command profile and runs LOAM (config `oc`) on every sweep,
// comparing the base pose with ground truth at each sweep's end.
Drift WalkAndLocalize(const Result<sim::Scenario>& scenario, const std::string& name, double seconds,
                      const CommandProfile& command = RoomWeave,
                      odometry::LidarOdometryConfig oc = odometry::LidarOdometryConfig{}) {
  sim::InstallMujocoMessageHandlers();
  EXPECT_TRUE(scenario.ok()) << (scenario.ok() ? "" : scenario.error());
  if (!scenario.ok()) return Drift{};
  auto walker = sim::StandInWalker::Create(sim::StandInWalkerConfig{}, scenario->robot.start, 0.0);
  sim::SimulationConfig c;
  c.sensors.depth_front.enabled = c.sensors.depth_rear.enabled = false;
  auto sim = sim::Simulation::Create(*scenario, c, std::make_unique<sim::StandInWalker>(*walker));
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error());
  oc.initial_base_in_odom = (*sim)->GroundTruth().base_in_world;
  auto loam = odometry::LidarOdometry::Create(oc);
  EXPECT_TRUE(loam.ok());
  Drift d;
  double sum_sq = 0.0, last_err = 0.0;
  int n = 0;
  Pose2D last_truth = ToPose2D((*sim)->GroundTruth().base_in_world);
  while ((*sim)->time() < seconds) {
    const double t = (*sim)->time();
    sim::SensorOutput out = (*sim)->Step(command(t));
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
  std::printf("%s: %.2f m walked, ATE RMSE %.4f m, final drift %.3f %%\n", name.c_str(), d.distance, d.ate_rmse,
              d.final_drift_pct);
  return d;
}

TEST(LoamInSim, PaperRoomDriftsUnderOnePercent) {
  // paper_hw_static: 10 m x 8 m room with two boxes; start (1, 4.3) heading +x.
  const Drift d = WalkAndLocalize(sim::LoadScenario("scenarios/paper_hw_static.yaml"), "paper_hw_static", 12.0);
  EXPECT_GT(d.distance, 4.0);
  EXPECT_LT(d.ate_rmse, 0.06) << "ATE RMSE " << d.ate_rmse << " m over " << d.distance << " m";
  EXPECT_LT(d.final_drift_pct, 1.0) << "final drift " << d.final_drift_pct << " %";
}

TEST(LoamInSim, DynamicObstacleCrossingTheViewDoesNotPullTheEstimate) {
  // paper_hw_dynamic: box B sets off at t = 6 s and crosses the robot's view.
  const Drift d = WalkAndLocalize(sim::LoadScenario("scenarios/paper_hw_dynamic.yaml"), "paper_hw_dynamic", 12.0);
  EXPECT_GT(d.distance, 4.0);
  EXPECT_LT(d.ate_rmse, 0.06) << "ATE RMSE " << d.ate_rmse << " m over " << d.distance << " m";
  EXPECT_LT(d.final_drift_pct, 1.0) << "final drift " << d.final_drift_pct << " %";
}

// An open field (no walls) of thin vertical trees, some 0.8-1.5 m beside the walked lane:
// LOAM's features are the trees' silhouettes and the floor only. The forest tests run
// odometry::ForestOdometry(), the configuration the navigator runs.
constexpr const char* kForest = R"(
name: forest
seed: 3
duration: 90
world:
  obstacles:
    - {shape: cylinder, xy: [2.0, 0.9], radius: 0.12, height: 2.0}
    - {shape: cylinder, xy: [3.2, -0.9], radius: 0.15, height: 2.0}
    - {shape: cylinder, xy: [4.1, 1.1], radius: 0.1, height: 2.0}
    - {shape: cylinder, xy: [5.0, -1.0], radius: 0.15, height: 2.0}
    - {shape: cylinder, xy: [6.3, 0.9], radius: 0.12, height: 2.0}
    - {shape: cylinder, xy: [7.0, -1.2], radius: 0.15, height: 2.0}
    - {shape: cylinder, xy: [2.8, 1.8], radius: 0.12, height: 2.0}
    - {shape: cylinder, xy: [5.6, 1.9], radius: 0.12, height: 2.0}
    - {shape: cylinder, xy: [8.0, 1.0], radius: 0.1, height: 2.0}
    - {shape: cylinder, xy: [1.0, -1.5], radius: 0.12, height: 2.0}
robot: {start: [0.0, 0.0, 0.0]}
goals: [{time: 0, pose: [8.5, 0.0, 0.0]}]
)";

// 0.4 m/s along y = 0 with a zero-mean weave (heading +-0.25 rad, lateral +-0.13 m).
Twist2D ForestLane(double t) { return Twist2D{0.4, 0.0, 0.2 * std::cos(2.0 * M_PI * t / 8.0)}; }

TEST(LoamInSim, OpenForestOfThinTreesDriftsUnderThreePercent) {
  // Measured: ATE 0.142 m, drift 2.31 % at first; 0.10 m, 2.2 % with the scan-to-scan motion
  // model; 0.074 m, 1.49 % with ground returns kept out of the edges (ground_label.hpp).
  const Drift d = WalkAndLocalize(sim::ParseScenario(kForest, "forest.yaml"), "forest", 20.0, ForestLane,
                                  odometry::ForestOdometry());
  EXPECT_GT(d.distance, 6.0);
  EXPECT_LT(d.ate_rmse, 0.12) << "ATE RMSE " << d.ate_rmse << " m over " << d.distance << " m";
  EXPECT_LT(d.final_drift_pct, 2.5) << "final drift " << d.final_drift_pct << " %";
}

// The issue's forest (two trees only 0.3 m beside the lane y = -0.5), walked at TEB's top speed.
constexpr const char* kCloseForest = R"(
name: close_forest
seed: 3
duration: 90
world:
  obstacles:
    - {shape: cylinder, xy: [2.0, 0.4], radius: 0.12, height: 2.0}
    - {shape: cylinder, xy: [3.2, -0.8], radius: 0.15, height: 2.0}
    - {shape: cylinder, xy: [4.1, 0.9], radius: 0.1, height: 2.0}
    - {shape: cylinder, xy: [5.0, -0.2], radius: 0.15, height: 2.0}
    - {shape: cylinder, xy: [6.3, 0.6], radius: 0.12, height: 2.0}
    - {shape: cylinder, xy: [7.0, -1.0], radius: 0.15, height: 2.0}
    - {shape: cylinder, xy: [2.8, 1.6], radius: 0.12, height: 2.0}
    - {shape: cylinder, xy: [5.6, 1.7], radius: 0.12, height: 2.0}
robot: {start: [0.0, -0.5, 0.0]}
goals: [{time: 0, pose: [8.5, 0.0, 0.0]}]
)";

TEST(LoamInSim, CloseForestAtTopSpeedDoesNotRunAway) {
  // Measured: at first one scan-to-map fix jumped ~1.4 m, the jump was replayed as velocity and
  // the estimate ran away (ATE 25 m, drift 457 %); with the scan-to-scan motion model ATE 0.23 m,
  // drift 3.6 %; with ground returns kept out of the edges ATE 0.122 m, drift 1.79 %.
  const auto fast = [](double t) { return Twist2D{0.5, 0.0, 0.2 * std::cos(2.0 * M_PI * t / 8.0)}; };
  const Drift d = WalkAndLocalize(sim::ParseScenario(kCloseForest, "close_forest.yaml"), "close_forest", 20.0, fast,
                                  odometry::ForestOdometry());
  EXPECT_GT(d.distance, 8.0);
  EXPECT_LT(d.ate_rmse, 0.2) << "ATE RMSE " << d.ate_rmse << " m over " << d.distance << " m";
  EXPECT_LT(d.final_drift_pct, 3.0) << "final drift " << d.final_drift_pct << " %";
}

}  // namespace
}  // namespace bipednav
