// CloudFilter: transforms with a known pose (hand-computed values), range crop, pass-through,
// voxel-grid reduction against the analytic voxel count, fusion and statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "nav/perception/cloud_filter.hpp"
#include "tests/perception/synthetic_scene.hpp"

namespace bipednav::perception {
namespace {

CloudFilter NoVoxel() {
  CloudFilterConfig c;
  c.voxel_leaf_size = 0.0;
  return CloudFilter::Create(c).value();
}

TEST(CloudFilter, TransformWithKnownPose) {
  DepthCloud cloud;
  cloud.sensor_to_base = synthetic::FrontCameraToBase();  // (0.062, 0.025, -0.025), pitch 45° down
  cloud.points = {{1.0f, 0.0f, 0.0f}, {1.0f, 0.5f, 0.0f}};
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(1.0, 2.0, 0.975);
  base.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const FilteredCloud f = NoVoxel().Filter({cloud}, base);
  ASSERT_EQ(f.points.size(), 2u);
  // By hand: pitch maps (1,0,0) to (0.70711, 0, -0.70711); + mount → (0.76911, 0.025, -0.73211);
  // yaw 90° maps (x, y) to (-y, x) → (-0.025, 0.76911); + base → (0.975, 2.76911, 0.24289).
  EXPECT_NEAR(f.points[0].x(), 0.975f, 1e-5);
  EXPECT_NEAR(f.points[0].y(), 2.769107f, 1e-5);
  EXPECT_NEAR(f.points[0].z(), 0.242893f, 1e-5);
  // (1, 0.5, 0): y is unaffected by the pitch → (0.76911, 0.525, -0.73211) → x = 1 - 0.525.
  EXPECT_NEAR(f.points[1].x(), 0.475f, 1e-5);
  EXPECT_NEAR(f.points[1].y(), 2.769107f, 1e-5);
  ASSERT_EQ(f.sensor_origins.size(), 1u);
  EXPECT_NEAR(f.origin.x(), 1.0f - 0.025f, 1e-6);
  EXPECT_NEAR(f.origin.y(), 2.062f, 1e-6);
  EXPECT_NEAR(f.origin.z(), 0.95f, 1e-6);
}

TEST(CloudFilter, RangeCropAndPassThrough) {
  DepthCloud cloud;  // sensor = base = odom origin, identity rotations
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.points = {{0.5f, 0.0f, 0.0f},  {2.8f, 0.0f, 0.0f},  {3.0f, 0.0f, 0.0f},    // 3.0 m > 2.9 m crop
                  {1.0f, 0.0f, -0.2f}, {1.0f, 0.0f, 1.9f},  {1.0f, 0.0f, -0.05f},  // below, above, ok
                  {nan, 0.0f, 0.0f}};
  const FilteredCloud f = NoVoxel().Filter({cloud}, Eigen::Isometry3d::Identity());
  ASSERT_EQ(f.points.size(), 3u);
  EXPECT_FLOAT_EQ(f.points[0].x(), 0.5f);
  EXPECT_FLOAT_EQ(f.points[1].x(), 2.8f);
  EXPECT_FLOAT_EQ(f.points[2].z(), -0.05f);
  EXPECT_EQ(f.stats.points_in, 7u);
  EXPECT_EQ(f.stats.points_after_crop, 3u);
  EXPECT_EQ(f.stats.points_out, 3u);
}

TEST(CloudFilter, VoxelGridReductionMatchesAnalyticCount) {
  // 100 x 100 points every 1 cm inside [0, 1)^2 at z = 0.5 (cell centres, away from voxel faces):
  // a 5 cm leaf leaves 20 x 20 voxels whose centroids are the voxel centres.
  DepthCloud cloud;
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 100; ++j) cloud.points.emplace_back(0.005f + 0.01f * i, 0.005f + 0.01f * j, 0.52f);
  }
  CloudFilterConfig c;
  c.max_range = 10.0;
  c.self_filter_radius = 0.0;
  const FilteredCloud f = CloudFilter::Create(c).value().Filter({cloud}, Eigen::Isometry3d::Identity());
  ASSERT_EQ(f.points.size(), 400u);
  for (const Eigen::Vector3f& p : f.points) {
    const float fx = p.x() / 0.05f - std::floor(p.x() / 0.05f);
    EXPECT_NEAR(fx, 0.5f, 1e-3);
    EXPECT_NEAR(p.z(), 0.52f, 1e-5);
  }
  EXPECT_NEAR(f.stats.Reduction(), 1.0 - 400.0 / 10000.0, 1e-12);
}

TEST(CloudFilter, FusesBothCamerasOfARenderedScene) {
  synthetic::Scene scene;
  scene.cylinders = {{1.5, 0.0, 0.15, 1.2}, {-1.4, 0.3, 0.15, 1.2}};
  const synthetic::CameraModel cam;
  const Eigen::Isometry3d base = synthetic::BaseInOdom(2.0, -1.0, 0.3);
  const DepthCloud front = synthetic::RenderDepth(scene, cam, synthetic::FrontCameraToBase(), base);
  const DepthCloud rear = synthetic::RenderDepth(scene, cam, synthetic::RearCameraToBase(), base);
  // Exact geometry check: no median (on the curved range field of a floor it moves points by
  // up to ~1 mm; tests/perception/test_depth_median_filter.cpp covers it).
  CloudFilterConfig config;
  config.median.window = 1;
  auto filter = CloudFilter::Create(config).value();
  const FilteredCloud both = filter.Filter({front, rear}, base);
  const FilteredCloud f = filter.Filter({front}, base);
  const FilteredCloud r = filter.Filter({rear}, base);
  EXPECT_EQ(both.stats.points_in, front.points.size() + rear.points.size());
  EXPECT_EQ(both.sensor_origins.size(), 2u);
  // The two views do not overlap, so the fused voxel count is the sum.
  EXPECT_EQ(both.points.size(), f.points.size() + r.points.size());
  EXPECT_GT(both.stats.Reduction(), 0.5);
  // Every output point is in range of one camera, and the floor is at z = 0 in odom.
  for (const Eigen::Vector3f& p : both.points) {
    const float d = std::min((p - both.sensor_origins[0]).norm(), (p - both.sensor_origins[1]).norm());
    EXPECT_LE(d, 2.9f + 0.05f);
    EXPECT_GE(p.z(), -1e-4f);
  }
  // Front and rear origins: the base at (2, -1), yaw 0.3, cameras 0.062 m apart along x.
  EXPECT_NEAR((both.sensor_origins[0] - both.sensor_origins[1]).norm(), 0.062f, 1e-5);
}

TEST(CloudFilter, MedianStepCutsFarRangeNoiseOfARenderedFrame) {
  // A wall-and-floor view with the D430 noise model: the fused cloud's far points (range
  // 2-2.9 m) lie closer to the true surfaces with the median step than without it.
  synthetic::Scene scene;
  scene.boxes = {{2.2, -3.0, 3.0, 3.0, 1.5}};  // a wall 2.2 m ahead
  synthetic::CameraModel cam;
  const Eigen::Isometry3d base = synthetic::BaseInOdom(0.0, 0.0, 0.0);
  DepthCloud front = synthetic::RenderDepth(scene, cam, synthetic::FrontCameraToBase(), base);
  std::mt19937 rng(3);
  synthetic::AddStereoNoise(&front, 0.0036, rng);
  auto rms_error = [&](int window) {
    CloudFilterConfig c;
    c.voxel_leaf_size = 0.0;
    c.median.window = window;
    const FilteredCloud f = CloudFilter::Create(c).value().Filter({front}, base);
    double sum = 0.0;
    std::size_t n = 0;
    for (const Eigen::Vector3f& p : f.points) {
      if ((p - f.origin).norm() < 2.0f) continue;
      const double e = std::min(std::fabs(p.z()), std::fabs(p.x() - 2.2f));  // floor or wall face
      sum += e * e;
      ++n;
    }
    EXPECT_GT(n, 200u);
    return std::sqrt(sum / static_cast<double>(n));
  };
  const double raw = rms_error(1), filtered = rms_error(3);
  EXPECT_LT(filtered, 0.6 * raw) << "raw " << raw << " m, median " << filtered << " m";
}

TEST(CloudFilter, SelfFilterDropsPointsAroundTheBase) {
  DepthCloud cloud;  // sensor = base frame; base at (2, 1) in odom
  cloud.points = {{0.2f, 0.0f, 0.0f}, {0.0f, -0.24f, 0.3f}, {0.26f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(2.0, 1.0, 0.5);
  CloudFilterConfig c;
  c.voxel_leaf_size = 0.0;
  const FilteredCloud f = CloudFilter::Create(c).value().Filter({cloud}, base);
  ASSERT_EQ(f.points.size(), 2u);  // the two points within 0.25 m (x-y) of the base are gone
  EXPECT_NEAR(f.points[0].x(), 2.26f, 1e-6);
  c.self_filter_radius = 0.0;
  EXPECT_EQ(CloudFilter::Create(c).value().Filter({cloud}, base).points.size(), 4u);
}

TEST(CloudFilter, RejectsBadConfig) {
  CloudFilterConfig c;
  c.max_range = 0.0;
  EXPECT_FALSE(CloudFilter::Create(c).ok());
  c = CloudFilterConfig{};
  c.voxel_leaf_size = 0.001;
  EXPECT_FALSE(CloudFilter::Create(c).ok());
  c = CloudFilterConfig{};
  c.max_obstacle_height = -1.0;
  EXPECT_FALSE(CloudFilter::Create(c).ok());
  c = CloudFilterConfig{};
  c.median.window = 4;
  const auto bad_median = CloudFilter::Create(c);
  ASSERT_FALSE(bad_median.ok());
  EXPECT_NE(bad_median.error().find("median"), std::string::npos) << bad_median.error();
  EXPECT_EQ(CloudFilter::Create({}).value().Filter(std::vector<DepthCloud>{}, Eigen::Isometry3d::Identity()).points.size(), 0u);
}

}  // namespace
}  // namespace bipednav::perception
