// MapBuilder end to end on rendered synthetic depth frames (floor + cylinders, both pelvis
// cameras): obstacles land where the cylinders are, and a moving obstacle leaves no lethal
// ghost once its area is seen free. (The simulator integration tests reuse the same entry point.)
#include <gtest/gtest.h>

#include <cmath>

#include "nav/mapping/map_builder.hpp"
#include "tests/perception/synthetic_scene.hpp"

namespace bipednav::mapping {
namespace {

using synthetic::Cylinder;

SensorFrameReport See(MapBuilder* mb, const synthetic::Scene& scene, double x, double y, double yaw) {
  const Eigen::Isometry3d base = synthetic::BaseInOdom(x, y, yaw);
  const synthetic::CameraModel cam;
  const DepthCloud front = synthetic::RenderDepth(scene, cam, synthetic::FrontCameraToBase(), base);
  const DepthCloud rear = synthetic::RenderDepth(scene, cam, synthetic::RearCameraToBase(), base);
  return mb->AddSensorFrames({front, rear}, nullptr, base);
}

double DistanceToNearest(const std::vector<Cylinder>& cs, double x, double y) {
  double best = 1e9;
  for (const Cylinder& c : cs) best = std::min(best, std::hypot(x - c.x, y - c.y) - c.radius);
  return best;
}

TEST(MapBuilder, ObstaclesLandOnTheCylinders) {
  auto mb = MapBuilder::Create({}).value();
  synthetic::Scene scene;
  scene.cylinders = {{1.5, 0.3, 0.15, 1.2}, {1.2, -0.7, 0.15, 1.2}, {-1.3, 0.2, 0.25, 1.7}};
  const SensorFrameReport r = See(&mb, scene, 0.0, 0.0, 0.0);
  EXPECT_TRUE(r.ground_plane_found);
  EXPECT_GT(r.obstacle_points, 30u);
  EXPECT_GT(r.filter.Reduction(), 0.8);
  EXPECT_GT(mb.average_reduction(), 0.8);
  mb.UpdateGlobalMap(Pose2D{});
  mb.UpdateLocalMap(Pose2D{});
  for (const CostGrid* grid : {&mb.global_map().grid(), &mb.local_map().grid()}) {
    const GridGeometry& g = grid->geometry;
    std::vector<int> hits(scene.cylinders.size(), 0);
    for (std::size_t k = 0; k < grid->cells.size(); ++k) {
      if (grid->cells[k] != cost::kLethal) continue;
      const Cell c = g.CellOf(k);
      const double x = g.CellCenterX(c.i), y = g.CellCenterY(c.j);
      // No false positives: every lethal cell touches a cylinder (cell half-diagonal slack).
      ASSERT_LE(DistanceToNearest(scene.cylinders, x, y), 0.75 * g.resolution + 0.01) << x << "," << y;
      for (std::size_t n = 0; n < scene.cylinders.size(); ++n) {
        if (std::hypot(x - scene.cylinders[n].x, y - scene.cylinders[n].y) < scene.cylinders[n].radius + 0.1) ++hits[n];
      }
    }
    for (int h : hits) EXPECT_GE(h, 2);  // every cylinder (front and rear views) is in the map
  }
  // Local map: inflation around the obstacles, free far from them.
  const LocalMap& local = mb.local_map();
  const Cell near = *local.geometry().WorldToCell(1.5 - 0.15 - 0.22, 0.3);
  EXPECT_EQ(local.grid().At(near), cost::kInscribed);
  EXPECT_EQ(local.grid().At(*local.geometry().WorldToCell(0.6, 1.5)), cost::kFree);
}

TEST(MapBuilder, MovingObstacleLeavesNoLethalGhost) {
  auto mb = MapBuilder::Create({}).value();
  const Cylinder fixed{2.0, -1.2, 0.15, 1.2};
  // A person-sized cylinder crosses in front of the robot from y = -1 to y = 1 at x = 1.4 ...
  for (int step = 0; step <= 10; ++step) {
    synthetic::Scene scene;
    scene.cylinders = {fixed, {1.4, -1.0 + 0.2 * step, 0.25, 1.7}};
    See(&mb, scene, 0.0, 0.0, 0.0);
    if (step % 5 == 0) mb.UpdateGlobalMap(Pose2D{});
    mb.UpdateLocalMap(Pose2D{});
  }
  // ... then walks out of view; the robot keeps looking at the now free floor.
  synthetic::Scene scene;
  scene.cylinders = {fixed, {1.4, 6.0, 0.25, 1.7}};
  for (int k = 0; k < 2; ++k) {
    See(&mb, scene, 0.0, 0.0, 0.0);
    mb.UpdateGlobalMap(Pose2D{});
    mb.UpdateLocalMap(Pose2D{});
  }
  for (const CostGrid* grid : {&mb.global_map().grid(), &mb.local_map().grid()}) {
    const GridGeometry& g = grid->geometry;
    int swept_lethal = 0, fixed_lethal = 0;
    for (std::size_t k = 0; k < grid->cells.size(); ++k) {
      if (grid->cells[k] != cost::kLethal) continue;
      const Cell c = g.CellOf(k);
      const double x = g.CellCenterX(c.i), y = g.CellCenterY(c.j);
      if (std::hypot(x - fixed.x, y - fixed.y) < fixed.radius + 0.1) {
        ++fixed_lethal;
      } else if (std::fabs(x - 1.4) < 0.4 && std::fabs(y) < 1.4) {
        ++swept_lethal;
      }
    }
    EXPECT_EQ(swept_lethal, 0);
    EXPECT_GE(fixed_lethal, 1);  // the static obstacle stays
  }
}

TEST(MapBuilder, GroundHeightShiftForAnOdometryFrameAboveTheFloor) {
  // The same scene seen in an odometry frame whose origin is 1.475 m above the floor (LOAM's
  // initial LiDAR pose): with the shifted config the maps are identical.
  synthetic::Scene scene;
  scene.cylinders = {{1.5, 0.3, 0.15, 1.2}, {-1.3, 0.2, 0.25, 1.7}};
  auto ground = MapBuilder::Create({}).value();
  See(&ground, scene, 0.0, 0.0, 0.0);
  ground.UpdateGlobalMap(Pose2D{});
  const double floor_z = -1.475;
  auto lifted = MapBuilder::Create(WithGroundHeight({}, floor_z)).value();
  const Eigen::Isometry3d base = synthetic::BaseInOdom(0.0, 0.0, 0.0);
  const synthetic::CameraModel cam;
  const DepthCloud front = synthetic::RenderDepth(scene, cam, synthetic::FrontCameraToBase(), base);
  const DepthCloud rear = synthetic::RenderDepth(scene, cam, synthetic::RearCameraToBase(), base);
  Eigen::Isometry3d base_lifted = base;
  base_lifted.translation().z() += floor_z;
  const SensorFrameReport r = lifted.AddSensorFrames({front, rear}, nullptr, base_lifted);
  EXPECT_TRUE(r.ground_plane_found);
  lifted.UpdateGlobalMap(Pose2D{});
  EXPECT_EQ(lifted.global_map().grid().cells, ground.global_map().grid().cells);
  // Without the shift, nothing would be right: the floor is 1.475 m below the pass-through.
  auto wrong = MapBuilder::Create({}).value();
  EXPECT_EQ(wrong.AddSensorFrames({front, rear}, nullptr, base_lifted).filter.points_out, 0u);
}

TEST(MapBuilder, LidarSourceIsOptional) {
  MapBuilderConfig c;
  LidarSweep sweep;
  sweep.sensor_to_base.translation() = Eigen::Vector3d(0.025, 0.0, 0.475);
  LidarPoint p;
  p.position = Eigen::Vector3f(0.0f, 1.5f, -1.0f);  // side obstacle at z ≈ 0.45 m, left of the robot
  sweep.points.push_back(p);
  const Eigen::Isometry3d base = synthetic::BaseInOdom(0.0, 0.0, 0.0);
  {
    // Default: the sweep's obstacles are extracted for the moving-obstacle tracker only.
    auto mb = MapBuilder::Create(c).value();
    EXPECT_EQ(mb.AddSensorFrames(std::vector<DepthCloud>{}, &sweep, base).lidar_obstacle_points, 1u);
    mb.UpdateGlobalMap(Pose2D{});
    EXPECT_EQ(mb.global_map().grid().At(*mb.global_map().geometry().WorldToCell(0.025, 1.5)), cost::kFree);
  }
  {
    MapBuilderConfig untracked = c;
    untracked.tracking_source = TrackingSource::kNone;
    auto mb = MapBuilder::Create(untracked).value();
    EXPECT_EQ(mb.AddSensorFrames(std::vector<DepthCloud>{}, &sweep, base).lidar_obstacle_points, 0u);
  }
  c.use_lidar = true;
  auto mb = MapBuilder::Create(c).value();
  EXPECT_EQ(mb.AddSensorFrames(std::vector<DepthCloud>{}, &sweep, base).lidar_obstacle_points, 1u);
  mb.UpdateGlobalMap(Pose2D{});
  EXPECT_EQ(mb.global_map().grid().At(*mb.global_map().geometry().WorldToCell(0.025, 1.5)), cost::kLethal);
  c.depth_filter.max_range = -1.0;
  EXPECT_FALSE(MapBuilder::Create(c).ok());
}

// A cylinder walking at 0.5 m/s seen by the LiDAR becomes a tracked mover; the depth points on
// it then reach the local map (TEB avoids where it is) but not the global map (D* Lite plans on
// the static world), while a static cylinder in the same frame is in both.
TEST(MapBuilder, TrackedMoversStayOutOfTheGlobalMap) {
  MapBuilderConfig c;
  auto mb = MapBuilder::Create(c).value();
  const Eigen::Isometry3d base = synthetic::BaseInOdom(0.0, 0.0, 0.0);
  LidarSweep sweep;
  sweep.sensor_to_base.translation() = Eigen::Vector3d(0.0, 0.0, 0.475);
  const Eigen::Vector2d start(1.6, -0.6), velocity(0.0, 0.5);
  double t = 0.0;
  for (int k = 0; k < 12; ++k, t += 0.1) {
    const Eigen::Vector2d centre = start + velocity * t;
    sweep.stamp = t - 0.05;  // mid-sweep at t
    sweep.points.clear();
    for (double a = 2.3; a <= 4.0; a += 0.05) {       // the side facing the robot
      for (double z = -1.0; z <= 0.3; z += 0.1) {     // sensor frame: 0.45 ... 1.75 m above the floor
        LidarPoint p;
        p.position = Eigen::Vector3f(static_cast<float>(centre.x() + 0.25 * std::cos(a)),
                                     static_cast<float>(centre.y() + 0.25 * std::sin(a)), static_cast<float>(z));
        sweep.points.push_back(p);
      }
    }
    mb.AddSensorFrames(std::vector<DepthCloud>{}, &sweep, base);
  }
  const auto movers = mb.moving_obstacles();
  ASSERT_EQ(movers.size(), 1u);
  EXPECT_NEAR(movers[0].velocity.y(), 0.5, 0.05);
  // The depth frame at t: the mover (now at y = -0.6 + 0.5 t) and a static cylinder.
  const Eigen::Vector2d now = start + velocity * (t - 0.1);
  synthetic::Scene scene;
  scene.cylinders = {{now.x(), now.y(), 0.25, 1.7}, {1.6, 0.8, 0.15, 1.2}};
  DepthCloud front = synthetic::RenderDepth(scene, synthetic::CameraModel{}, synthetic::FrontCameraToBase(), base);
  front.stamp = t - 0.1;
  const SensorFrameReport r = mb.AddSensorFrames({front}, nullptr, base);
  EXPECT_GT(r.points_on_movers, 20u);
  mb.UpdateGlobalMap(Pose2D{});
  mb.UpdateLocalMap(Pose2D{});
  auto lethal_near = [](const CostGrid& g, const Eigen::Vector2d& p) {
    int n = 0;
    for (std::size_t k = 0; k < g.cells.size(); ++k) {
      const Cell cell = g.geometry.CellOf(k);
      const Eigen::Vector2d q(g.geometry.CellCenterX(cell.i), g.geometry.CellCenterY(cell.j));
      n += g.cells[k] == cost::kLethal && (q - p).norm() < 0.35;
    }
    return n;
  };
  EXPECT_EQ(lethal_near(mb.global_map().grid(), now), 0) << "the mover is in the global map";
  EXPECT_GT(lethal_near(mb.local_map().grid(), now), 0) << "the mover is missing from the local map";
  EXPECT_GT(lethal_near(mb.global_map().grid(), {1.6, 0.8}), 0) << "the static cylinder is missing";
}

}  // namespace
}  // namespace bipednav::mapping
