// The Navigator fed by fake sensors: a unicycle "walker" that moves exactly as commanded, a
// proprioceptive odometry reading that reports that motion, the true pose as the ground_truth
// localisation source, and a front depth camera whose cloud is computed here from the geometry
// of a floor and a wall (no simulator). Checked against that geometry: the robot reaches a goal
// behind the wall without its footprint touching it, the maps mark the wall where it is and not
// elsewhere, and every stage that ran was timed (and only those).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "nav/navigator/navigator.hpp"

namespace bipednav::nav {
namespace {

constexpr double kStep = 0.005;        // s, the control step
constexpr double kBaseHeight = 1.0;    // m, base above the floor
const Eigen::Vector2d kWallA(1.5, -0.6), kWallB(1.5, 0.6);  // a wall segment, 1.2 m wide

double WallDistance(double x, double y) {
  const Eigen::Vector2d p(x, y), ab = kWallB - kWallA;
  const double u = std::clamp((p - kWallA).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (kWallA + u * ab)).norm();
}

Eigen::Isometry3d BasePose(const Pose2D& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x, p.y, kBaseHeight);
  t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

// What a forward-looking depth camera at the base would return: floor points in front of the
// robot and the wall's surface points, within 2.8 m and ahead of the base, in the sensor frame
// (= base frame here).
DepthCloud FakeDepth(const Pose2D& pose, double stamp) {
  DepthCloud cloud;
  cloud.sensor_name = "depth_front";
  cloud.stamp = stamp;
  const Eigen::Isometry3d world_from_base = BasePose(pose);
  const Eigen::Isometry3d base_from_world = world_from_base.inverse();
  auto add = [&](const Eigen::Vector3d& w) {
    const Eigen::Vector3d b = base_from_world * w;
    if (b.x() > 0.2 && b.norm() < 2.8 && std::abs(std::atan2(b.y(), b.x())) < 0.75) cloud.points.push_back(b.cast<float>());
  };
  for (double xb = 0.3; xb <= 2.6; xb += 0.05) {
    for (double yb = -1.5; yb <= 1.5; yb += 0.05) {
      const Eigen::Vector3d w = world_from_base * Eigen::Vector3d(xb, yb, -kBaseHeight);
      if (!(std::abs(w.x() - 1.5) < 0.05 && std::abs(w.y()) <= 0.6)) add(w);  // no floor under the wall
    }
  }
  for (double y = kWallA.y(); y <= kWallB.y() + 1e-9; y += 0.03) {
    for (double z = 0.1; z <= 1.2; z += 0.05) add(Eigen::Vector3d(kWallA.x(), y, z));
  }
  return cloud;
}

NavigatorConfig GroundTruthConfig() {
  NavigatorConfig c;
  c.localization = odometry::LocalizationSource::kGroundTruth;
  return c;
}

TEST(Navigator, ReachesAGoalBehindAWallSeenOnlyByAFakeDepthCamera) {
  Pose2D pose{0.0, 0.0, 0.0};
  auto created = Navigator::Create(GroundTruthConfig(), BasePose(pose), 0.0);
  ASSERT_TRUE(created.ok()) << created.error();
  Navigator& nav = **created;
  const Pose2D goal{3.0, 0.0, 0.0};
  ASSERT_TRUE(nav.SetGoal(goal, 0.1, 0.1));
  Twist2D command;
  double min_wall_distance = std::numeric_limits<double>::infinity();
  std::set<std::string> stages;
  ExecutiveOutput out;
  int step = 0;
  for (; step < static_cast<int>(60.0 / kStep); ++step) {
    const double t = (step + 1) * kStep;
    // The walker moves exactly as commanded (heading frame twist, integrated at mid-step yaw).
    const double mid_yaw = pose.yaw + 0.5 * command.wz * kStep;
    pose.x += (command.vx * std::cos(mid_yaw) - command.vy * std::sin(mid_yaw)) * kStep;
    pose.y += (command.vx * std::sin(mid_yaw) + command.vy * std::cos(mid_yaw)) * kStep;
    pose.yaw = NormalizeAngle(pose.yaw + command.wz * kStep);
    min_wall_distance = std::min(min_wall_distance, WallDistance(pose.x, pose.y));
    NavigatorInputs in;
    in.now = t;
    in.odometry.stamp = t;
    in.odometry.dt = kStep;
    in.odometry.velocity = command;
    in.odometry.height = kBaseHeight;
    const Eigen::Isometry3d truth = BasePose(pose);
    in.true_base = &truth;
    std::vector<DepthCloud> depth;
    if (step % 20 == 0) depth.push_back(FakeDepth(pose, t));  // 10 Hz
    in.depth = &depth;
    out = nav.Step(in);
    for (const StageTiming& s : nav.TakeTimings()) stages.insert(s.stage);
    command = out.command;
    if (out.state == ExecutiveState::kSucceeded || out.state == ExecutiveState::kFailed) break;
  }
  ASSERT_EQ(out.state, ExecutiveState::kSucceeded) << nav.executive().last_reason() << " at t = " << step * kStep;
  EXPECT_LE(Distance(pose, goal), 0.1 + 1e-9);
  EXPECT_DOUBLE_EQ(nav.EstimatedPose().x, pose.x);  // ground truth source: the estimate is the truth
  // The footprint (0.3 m) never touched the wall.
  EXPECT_GT(min_wall_distance, 0.3);
  // The global map marks the wall's cells and leaves the open floor free.
  const CostGrid& global = nav.maps().global_map().grid();
  const auto wall_cell = global.geometry.WorldToCell(1.5, 0.0);
  ASSERT_TRUE(wall_cell.has_value());
  EXPECT_TRUE(cost::IsLethal(global.At(*wall_cell)));
  const auto open_cell = global.geometry.WorldToCell(0.5, 0.0);
  ASSERT_TRUE(open_cell.has_value());
  EXPECT_EQ(global.At(*open_cell), cost::kFree);
  // Exactly the stages that ran were timed: no LOAM (ground truth source), no LiDAR (no sweeps).
  EXPECT_EQ(stages, (std::set<std::string>{"filtering", "segmentation", "global_costmap", "local_costmap",
                                           "global_planner", "local_planner"}));
}

TEST(Navigator, CreateRejectsBadStageRatesAndFootprint) {
  for (auto mutate : std::vector<void (*)(NavigatorConfig&)>{
           [](NavigatorConfig& c) { c.footprint_radius = 0.0; },
           [](NavigatorConfig& c) { c.global_map_frequency = 0.0; },
           [](NavigatorConfig& c) { c.local_map_frequency = NAN; },
           [](NavigatorConfig& c) { c.goal_tolerance_fraction = 1.5; }}) {
    NavigatorConfig c = GroundTruthConfig();
    mutate(c);
    EXPECT_FALSE(Navigator::Create(c, Eigen::Isometry3d::Identity(), 0.0).ok());
  }
}

// Nothing is overwritten: copies of the footprint or of TEB's limits that disagree are refused,
// naming the copy; WithFootprintRadius sets them all.
TEST(Navigator, CreateRefusesDisagreeingCopiesInsteadOfOverwritingThem) {
  const std::vector<std::pair<const char*, void (*)(NavigatorConfig&)>> cases = {
      {"local_planner.footprint_radius", [](NavigatorConfig& c) { c.local_planner.footprint_radius = 0.25; }},
      {"mapping.local_map.inflation.robot_radius", [](NavigatorConfig& c) { c.mapping.local_map.inflation.robot_radius = 0.2; }},
      {"passing.stop.robot_radius", [](NavigatorConfig& c) { c.passing.stop.robot_radius = 0.4; }},
      {"passing.decision.max_speed", [](NavigatorConfig& c) { c.local_planner.max_vel_x = 0.4; }},
      {"passing.decision.accel_limit", [](NavigatorConfig& c) { c.local_planner.acc_lim_x = 0.2; }},
      {"executive.max_vel_theta", [](NavigatorConfig& c) { c.executive.max_vel_theta = 0.8; }},
      {"mapping.global_map.inflation.robot_radius", [](NavigatorConfig& c) { c.footprint_radius = 0.35; }}};
  for (const auto& [copy, mutate] : cases) {
    NavigatorConfig c = GroundTruthConfig();
    mutate(c);
    const auto made = Navigator::Create(c, Eigen::Isometry3d::Identity(), 0.0);
    ASSERT_FALSE(made.ok()) << copy;
    EXPECT_NE(made.error().find(copy), std::string::npos) << made.error();
  }
  const NavigatorConfig wide = GroundTruthConfig().WithFootprintRadius(0.35);
  EXPECT_TRUE(Navigator::Create(wide, Eigen::Isometry3d::Identity(), 0.0).ok());
  EXPECT_EQ(wide.mapping.global_map.inflation.robot_radius, 0.35);
  EXPECT_EQ(wide.passing.head_on.robot_radius, 0.35);
}

}  // namespace
}  // namespace bipednav::nav
