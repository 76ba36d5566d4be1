// Localisation in the simulator (issue 13): the stand-in walker (with its gait sway) walks a
// scripted route while the simulated proprioceptive odometry and VLP-16 feed the Localizer
// (odometry fused with degeneracy-aware LOAM). The estimate is compared with the simulator's
// ground truth (ATE RMSE, final drift as a share of the distance walked) and with the same run
// dead-reckoned on odometry alone. Worlds: a furnished room, a box crossing the view, open
// forests, an empty field, a single wall and a long corridor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "nav/localization/localizer.hpp"
#include "sim/core/simulation.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/walker/standin_walker.hpp"
#include "sim/world/mujoco_messages.hpp"

namespace bipednav {
namespace {

struct Walk {
  double distance = 0.0;
  double ate_rmse = 0.0;
  double drift_pct = 0.0;           // fused, at the end
  double odometry_drift_pct = 0.0;  // odometry alone, at the end
  double degenerate_fraction = 0.0;
  int rejected = 0;
};

using CommandProfile = std::function<Twist2D(double t)>;

// 0.4 m/s with a slow left-right weave (yaw rate +-0.25 rad/s, period 8 s)
Twist2D RoomWeave(double t) { return Twist2D{0.4, 0.0, 0.25 * std::sin(2.0 * M_PI * t / 8.0)}; }

// Walks `seconds` of a scripted command profile; every cycle's odometry and sweep go to the
// Localizer, whose estimate is compared with ground truth at each sweep.
Walk WalkAndLocalize(const Result<sim::Scenario>& scenario, const std::string& name, double seconds,
                     const CommandProfile& command = RoomWeave) {
  sim::InstallMujocoMessageHandlers();
  EXPECT_TRUE(scenario.ok()) << (scenario.ok() ? "" : scenario.error());
  if (!scenario.ok()) return Walk{};
  auto walker = sim::StandInWalker::Create(sim::StandInWalkerConfig{}, scenario->robot.start, 0.0);
  sim::SimulationConfig c;
  c.sensors.depth_front.enabled = c.sensors.depth_rear.enabled = false;
  auto sim = sim::Simulation::Create(*scenario, c, std::make_unique<sim::StandInWalker>(*walker));
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error());
  auto localizer = localization::Localizer::Create({}, (*sim)->ControllerState().base_in_world, 0.0);
  EXPECT_TRUE(localizer.ok());
  Walk w;
  double sum_sq = 0.0;
  int n = 0;
  Pose2D last_truth = ToPose2D((*sim)->ControllerState().base_in_world);
  while ((*sim)->time() < seconds) {
    const sim::SensorOutput out = (*sim)->Step(command((*sim)->time()));
    localizer->Update(out.odometry, out.lidar ? &*out.lidar : nullptr, {});
    const Pose2D truth = ToPose2D((*sim)->ControllerState().base_in_world);
    w.distance += Distance(truth, last_truth);
    last_truth = truth;
    if (!out.lidar) continue;
    const double e = Distance(localizer->Pose(), truth);
    sum_sq += e * e;
    ++n;
  }
  w.ate_rmse = std::sqrt(sum_sq / std::max(n, 1));
  w.drift_pct = 100.0 * Distance(localizer->Pose(), last_truth) / std::max(w.distance, 1e-9);
  w.odometry_drift_pct = 100.0 * Distance(localizer->OdometryOnlyPose(), last_truth) / std::max(w.distance, 1e-9);
  w.degenerate_fraction = static_cast<double>(localizer->degenerate_sweeps()) / std::max(localizer->sweeps(), 1);
  w.rejected = localizer->rejected_fixes();
  EXPECT_TRUE((*sim)->warnings().empty());
  std::printf("%s: %.2f m walked, ATE %.4f m, drift %.3f %% (odometry alone %.3f %%), degenerate %.2f, rejected %d\n",
              name.c_str(), w.distance, w.ate_rmse, w.drift_pct, w.odometry_drift_pct, w.degenerate_fraction, w.rejected);
  return w;
}

TEST(LocalizationInSim, PaperRoomDriftsUnderOnePercent) {
  // paper_hw_static: 10 m x 8 m room with two boxes; start (1, 4.3) heading +x.
  const Walk w = WalkAndLocalize(sim::LoadScenario("scenarios/paper_hw_static.yaml"), "paper_hw_static", 12.0);
  EXPECT_GT(w.distance, 4.0);
  EXPECT_LT(w.ate_rmse, 0.05);
  EXPECT_LT(w.drift_pct, 1.0);
  EXPECT_LT(w.drift_pct, w.odometry_drift_pct);
  EXPECT_LT(w.degenerate_fraction, 0.1);
}

TEST(LocalizationInSim, DynamicObstacleCrossingTheViewDoesNotPullTheEstimate) {
  // paper_hw_dynamic: box B sets off at t = 6 s and crosses the robot's view.
  const Walk w = WalkAndLocalize(sim::LoadScenario("scenarios/paper_hw_dynamic.yaml"), "paper_hw_dynamic", 12.0);
  EXPECT_GT(w.distance, 4.0);
  EXPECT_LT(w.ate_rmse, 0.05);
  EXPECT_LT(w.drift_pct, 1.0);
}

// An open field (no walls) of thin vertical trees, some 0.8-1.5 m beside the walked lane:
// LOAM's features are the trees' silhouettes and the floor only.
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

TEST(LocalizationInSim, OpenForestOfThinTreesDriftsLessThanOdometry) {
  const Walk w = WalkAndLocalize(sim::ParseScenario(kForest, "forest.yaml"), "forest", 20.0, ForestLane);
  EXPECT_GT(w.distance, 6.0);
  EXPECT_LT(w.ate_rmse, 0.06);
  EXPECT_LT(w.drift_pct, 1.2);
  EXPECT_LT(w.drift_pct, w.odometry_drift_pct);
}

// Nothing but the floor: x, y and yaw are unobservable; the estimate is proprioception alone.
constexpr const char* kEmptyField = R"(
name: empty_field
seed: 5
duration: 90
robot: {start: [0.0, 0.0, 0.0]}
goals: [{time: 0, pose: [8.0, 0.0, 0.0]}]
)";

TEST(LocalizationInSim, EmptyFieldIsDegenerateAndFollowsOdometry) {
  const Walk w = WalkAndLocalize(sim::ParseScenario(kEmptyField, "empty_field.yaml"), "empty_field", 20.0, ForestLane);
  EXPECT_GT(w.distance, 6.0);
  EXPECT_GT(w.degenerate_fraction, 0.95);
  // Without structure the fused estimate is the odometry (the filter adds no error of its own).
  EXPECT_NEAR(w.drift_pct, w.odometry_drift_pct, 0.25 * w.odometry_drift_pct + 0.2);
  EXPECT_LT(w.drift_pct, 5.0);
}

// One long wall beside the lane: the direction along it is unobservable, the rest is not.
constexpr const char* kSingleWall = R"(
name: single_wall
seed: 6
duration: 90
world:
  obstacles:
    - {shape: box, xy: [5.0, 1.5], size: [80.0, 0.2], height: 2.0}
robot: {start: [0.0, 0.0, 0.0]}
goals: [{time: 0, pose: [8.0, 0.0, 0.0]}]
)";

TEST(LocalizationInSim, SingleWallConstrainsAllButTheDirectionAlongIt) {
  const Walk w = WalkAndLocalize(sim::ParseScenario(kSingleWall, "single_wall.yaml"), "single_wall", 20.0, ForestLane);
  EXPECT_GT(w.distance, 6.0);
  EXPECT_GT(w.degenerate_fraction, 0.8);
  EXPECT_LT(w.drift_pct, w.odometry_drift_pct);
}

TEST(LocalizationInSim, ACrowdWithoutStaticStructureDoesNotDragTheEstimate) {
  // Six pedestrians walking to and fro in an open field; no tracker here (the navigator's
  // tracker removes tracked movers' returns too): LOAM's map carving and the maturing of map
  // points alone keep them from pulling the estimate, which stays with the odometry.
  const Walk w = WalkAndLocalize(sim::LoadScenario("scenarios/crowd_only.yaml"), "crowd_only", 20.0, ForestLane);
  EXPECT_GT(w.distance, 6.0);
  EXPECT_GT(w.degenerate_fraction, 0.9);
  EXPECT_LT(w.drift_pct, w.odometry_drift_pct + 0.3);
}

}  // namespace
}  // namespace bipednav
