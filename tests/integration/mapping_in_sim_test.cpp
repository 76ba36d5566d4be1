// Perception and mapping in the simulator (issue 3): a cylinder walks across in front of the
// standing robot. While it is in view the local map has lethal cells where it truly is; after it
// has left and its corridor has been seen free again, no lethal cell is left behind (no ghosts).
// Static obstacles in view are mapped where they are.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "nav/mapping/map_builder.hpp"
#include "nav/navigator/navigator_config.hpp"
#include "sim/core/simulation.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/walker/standin_walker.hpp"
#include "sim/world/mujoco_messages.hpp"

namespace bipednav {
namespace {

constexpr const char* kCrossing = R"(
name: crossing_in_view
duration: 20
world:
  obstacles:
    - {shape: cylinder, xy: [1.6, -1.0], radius: 0.15, height: 1.2}
    - shape: cylinder
      radius: 0.25
      height: 1.7
      motion: {waypoints: [[2.0, -2.5], [2.0, 4.0]], speed: 0.8, start: 1.0, mode: once}
robot: {start: [0.0, 0.0, 0.0]}
goals: [{time: 0, pose: [-2.0, 0.0, 0.0]}]
)";

int LethalNear(const CostGrid& g, double x, double y, double radius) {
  int n = 0;
  for (std::size_t k = 0; k < g.cells.size(); ++k) {
    if (g.cells[k] != cost::kLethal) continue;
    const Cell c = g.geometry.CellOf(k);
    if (std::hypot(g.geometry.CellCenterX(c.i) - x, g.geometry.CellCenterY(c.j) - y) <= radius) ++n;
  }
  return n;
}

TEST(MappingInSim, MovingObstacleIsMappedWhileInViewAndLeavesNoGhost) {
  sim::InstallMujocoMessageHandlers();
  auto scenario = sim::ParseScenario(kCrossing, "crossing_in_view.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  auto walker = sim::StandInWalker::Create(sim::StandInWalkerConfig{}, scenario->robot.start, 0.0);
  sim::SimulationConfig c;
  c.sensors.lidar.enabled = false;
  auto sim = sim::Simulation::Create(*scenario, c, std::make_unique<sim::StandInWalker>(*walker));
  ASSERT_TRUE(sim.ok()) << sim.error();
  auto maps = mapping::MapBuilder::Create(mapping::MapBuilderConfig{});
  ASSERT_TRUE(maps.ok()) << maps.error();
  bool seen_in_passing = false;
  int static_hits = 0;
  double next_update = 0.1;
  while ((*sim)->time() < 9.0) {
    sim::SensorOutput out = (*sim)->Step(Twist2D{});
    const Eigen::Isometry3d base = (*sim)->ControllerState().base_in_world;
    if (!out.depth.empty()) maps->AddSensorFrames(out.depth, nullptr, base);
    if ((*sim)->time() + 1e-9 < next_update) continue;
    next_update += 0.1;
    maps->UpdateLocalMap(ToPose2D(base));
    const double t = (*sim)->time();
    const CostGrid& local = maps->local_map().grid();
    // The mover is at (2, -2.5 + 0.8 (t - 1)); in the camera's view for |y| < ~1.4.
    const double y = -2.5 + 0.8 * (t - 1.0);
    if (std::abs(y) < 0.6 && LethalNear(local, 2.0, y, 0.35) > 0) seen_in_passing = true;
    static_hits = LethalNear(local, 1.6, -1.0, 0.25);
  }
  EXPECT_TRUE(seen_in_passing) << "the moving cylinder never showed up where it was";
  EXPECT_GT(static_hits, 0) << "the static cylinder in view is not mapped";
  // At t = 9 s the mover is at y = 3.9, out of view: its corridor in view must be free again.
  const CostGrid& local = maps->local_map().grid();
  int ghosts = 0;
  for (double y = -0.8; y <= 0.8; y += 0.1) ghosts += LethalNear(local, 2.0, y, 0.3);
  EXPECT_EQ(ghosts, 0) << "lethal cells left behind where the cylinder passed";
  EXPECT_TRUE((*sim)->warnings().empty());
}

// The tracker on the simulated VLP-16 (the default tracking source): the cylinder crossing at
// 0.8 m/s along +y is reported as one mover with that velocity while in range, at its centre
// (the circle fitted to its visible side), and the static cylinder is not reported. Checked
// from t = 4.5 s: until ~3.4 s the mover touches the static cylinder (one merged cluster, which
// may go to either track), and the track's velocity fit spans its last second.
TEST(MappingInSim, LidarTrackerReportsTheCrossingCylindersVelocity) {
  sim::InstallMujocoMessageHandlers();
  auto scenario = sim::ParseScenario(kCrossing, "crossing_in_view.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  auto walker = sim::StandInWalker::Create(sim::StandInWalkerConfig{}, scenario->robot.start, 0.0);
  auto sim = sim::Simulation::Create(*scenario, sim::SimulationConfig{}, std::make_unique<sim::StandInWalker>(*walker));
  ASSERT_TRUE(sim.ok()) << sim.error();
  auto maps = mapping::MapBuilder::Create(mapping::MapBuilderConfig{});
  ASSERT_TRUE(maps.ok()) << maps.error();
  int checks = 0;
  while ((*sim)->time() < 7.0) {
    sim::SensorOutput out = (*sim)->Step(Twist2D{});
    if (!out.lidar) continue;
    maps->AddSensorFrames(std::vector<const DepthCloud*>{}, &*out.lidar, (*sim)->ControllerState().base_in_world);
    const double t = (*sim)->time();
    const double y = -2.5 + 0.8 * (t - 1.0);  // the mover's centre; it walks for t in [1, 9]
    if (t < 4.5 || std::abs(y) > 2.5) continue;
    const auto moving = maps->moving_obstacles();
    ASSERT_EQ(moving.size(), 1u) << "t = " << t;
    EXPECT_NEAR(moving[0].velocity.x(), 0.0, 0.1) << "t = " << t;
    EXPECT_NEAR(moving[0].velocity.y(), 0.8, 0.1) << "t = " << t;
    // The LiDAR sees the side facing the robot; the fitted circle's centre is the cylinder's.
    EXPECT_LT(std::hypot(moving[0].position.x() - 2.0, moving[0].position.y() - y), 0.06) << "t = " << t;
    ++checks;
  }
  EXPECT_GT(checks, 15);
}

}  // namespace
}  // namespace bipednav

namespace bipednav {
namespace {

// Ground-truth raster: the cells where noise-free depth rays of the same walk hit something
// above the floor (z > 5 cm), within the pipeline's range crop — the obstacles within sensor
// coverage. The global map built from the noisy frames must match it (IoU over occupied cells),
// in each paper scenario (issue #3: IoU >= 0.9). Measured (refit RANSAC plane + range median):
// sim_static 0.950, sim_dynamic 0.915 (moving obstacles), hw_static and hw_dynamic 0.975. With
// the refit alone: 0.915 / 0.879 / 0.868; with neither (the paper's 3-point plane, raw ranges),
// sim_static 0.77: a tilted plane labels far floor obstacle, and noise thickens far surfaces.
class GlobalMapRaster : public ::testing::TestWithParam<const char*> {};

TEST_P(GlobalMapRaster, MatchesTheGroundTruthRaster) {
  sim::InstallMujocoMessageHandlers();
  auto scenario = sim::LoadScenario(std::string("scenarios/") + GetParam() + ".yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  auto make = [&](bool noise) {
    auto walker = sim::StandInWalker::Create(sim::StandInWalkerConfig{}, scenario->robot.start, 0.0);
    sim::SimulationConfig c;
    c.sensors.lidar.enabled = false;
    if (!noise) c.sensors.depth_front.depth_noise_coeff = c.sensors.depth_rear.depth_noise_coeff = 0.0;
    auto s = sim::Simulation::Create(*scenario, c, std::make_unique<sim::StandInWalker>(*walker));
    EXPECT_TRUE(s.ok());
    return std::move(*s);
  };
  auto noisy = make(true), exact = make(false);
  const mapping::MapBuilderConfig mc = mapping::MapBuilderConfig{};
  auto maps = mapping::MapBuilder::Create(mc);
  ASSERT_TRUE(maps.ok()) << maps.error();
  std::set<std::pair<int, int>> truth;
  const double res = mc.global_map.resolution;
  while (noisy->time() < 8.0) {
    const Twist2D turn{0.0, 0.0, 0.8};  // look all around from the start
    sim::SensorOutput a = noisy->Step(turn), b = exact->Step(turn);
    const Eigen::Isometry3d base = noisy->ControllerState().base_in_world;
    if (!a.depth.empty()) maps->AddSensorFrames(a.depth, nullptr, base);
    for (const DepthCloud& f : b.depth) {
      const Eigen::Isometry3d sensor = exact->ControllerState().base_in_world * f.sensor_to_base;
      for (const Eigen::Vector3f& p : f.points) {
        if (p.norm() > mc.depth_filter.max_range) continue;
        const Eigen::Vector3d w = sensor * p.cast<double>();
        if (w.z() > 0.05) truth.insert({static_cast<int>(std::floor(w.x() / res)), static_cast<int>(std::floor(w.y() / res))});
      }
    }
  }
  maps->UpdateGlobalMap(ToPose2D(noisy->ControllerState().base_in_world));
  const CostGrid& g = maps->global_map().grid();
  std::set<std::pair<int, int>> mapped;
  for (std::size_t k = 0; k < g.cells.size(); ++k) {
    if (g.cells[k] != cost::kLethal) continue;
    const Cell c = g.geometry.CellOf(k);
    mapped.insert({static_cast<int>(std::floor(g.geometry.CellCenterX(c.i) / res)),
                   static_cast<int>(std::floor(g.geometry.CellCenterY(c.j) / res))});
  }
  std::size_t both = 0;
  for (const auto& c : mapped) both += truth.count(c);
  const double iou = static_cast<double>(both) / static_cast<double>(mapped.size() + truth.size() - both);
  std::printf("truth cells %zu, mapped %zu, both %zu, IoU %.3f\n", truth.size(), mapped.size(), both, iou);

  EXPECT_GT(truth.size(), 20u);
  EXPECT_GE(static_cast<double>(both) / static_cast<double>(truth.size()), 0.95) << "recall";
  EXPECT_GE(iou, 0.9);
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, GlobalMapRaster,
                         ::testing::Values("paper_sim_static", "paper_sim_dynamic", "paper_hw_static",
                                           "paper_hw_dynamic"));

}  // namespace
}  // namespace bipednav
