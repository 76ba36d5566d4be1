// LidarObstacleExtractor: returns classified by odometry-frame height after the extrinsics.
#include <gtest/gtest.h>

#include "nav/perception/lidar_obstacle_extractor.hpp"

namespace bipednav::perception {
namespace {

TEST(LidarObstacles, ClassifiesByHeightAndRange) {
  LidarSweep sweep;
  sweep.sensor_to_base.translation() = Eigen::Vector3d(0.025, 0.0, 0.475);  // VLP-16 on the torso
  auto add = [&](float x, float y, float z) {
    LidarPoint p;
    p.position = Eigen::Vector3f(x, y, z);
    sweep.points.push_back(p);
  };
  // Base at (1, 0, 1.0) yaw 0 → sensor at (1.025, 0, 1.475). Sensor-frame z = world z − 1.475.
  add(2.0f, 0.0f, -1.475f);   // floor, z = 0            → ground
  add(2.0f, 0.0f, -1.0f);     // z = 0.475              → obstacle
  add(0.0f, 3.0f, 0.2f);      // z = 1.675              → obstacle
  add(2.0f, 0.0f, 0.5f);      // z = 1.975 > 1.8         → dropped
  add(0.1f, 0.1f, -0.2f);     // 0.26 m: on the robot   → dropped
  add(9.0f, 0.0f, -1.0f);     // beyond 8 m             → dropped
  add(2.0f, 0.0f, -1.4f);     // z = 0.075 < 0.10       → ground
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(1.0, 0.0, 1.0);
  const auto ex = LidarObstacleExtractor::Create({}).value();
  const LidarObstacles out = ex.Extract(sweep, base);
  EXPECT_EQ(out.points_in, 7u);
  ASSERT_EQ(out.obstacles.size(), 2u);
  ASSERT_EQ(out.ground.size(), 2u);
  EXPECT_NEAR(out.obstacles[0].x(), 3.025f, 1e-5);
  EXPECT_NEAR(out.obstacles[0].z(), 0.475f, 1e-5);
  EXPECT_NEAR(out.obstacles[1].y(), 3.0f, 1e-5);
  EXPECT_NEAR(out.origin.z(), 1.475f, 1e-6);
  EXPECT_NEAR(out.ground[0].z(), 0.0f, 1e-5);
}

TEST(LidarObstacles, RejectsBadConfig) {
  LidarObstacleConfig c;
  c.min_range = 5.0;
  c.max_range = 4.0;
  EXPECT_FALSE(LidarObstacleExtractor::Create(c).ok());
  c = LidarObstacleConfig{};
  c.max_obstacle_height = 0.05;
  EXPECT_FALSE(LidarObstacleExtractor::Create(c).ok());
}

}  // namespace
}  // namespace bipednav::perception
