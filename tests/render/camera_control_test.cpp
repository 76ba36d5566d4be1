// Camera control: chase camera geometry and smoothing, top-down framing against an independent
// pinhole projection.
#include "sim/render/camera_control.hpp"
#include "sim/render/chase_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/render/test_scene.hpp"

namespace bipednav::sim::render {
namespace {

TEST(RenderChaseCameraTest, FirstUpdateSnapsBehindTheHeading) {
  auto cam = ChaseCamera::Create(ChaseCameraConfig{});
  ASSERT_TRUE(cam.ok()) << cam.error();
  const CameraView v = cam->Update({2.0, -1.0, 1.0}, M_PI / 2, 0.01);
  EXPECT_NEAR(v.lookat.x(), 2.0, 1e-12);
  EXPECT_NEAR(v.lookat.y(), -1.0, 1e-12);
  EXPECT_NEAR(v.lookat.z(), ChaseCameraConfig{}.lookat_height, 1e-12);
  EXPECT_NEAR(v.azimuth_deg, 90.0, 1e-9);
  // The eye is behind the robot: lookat minus distance times the viewing direction.
  const double el = v.elevation_deg * M_PI / 180.0;
  const double az = v.azimuth_deg * M_PI / 180.0;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
  const Eigen::Vector3d eye = v.lookat - v.distance * forward;
  EXPECT_NEAR(eye.x(), 2.0, 1e-9);
  EXPECT_LT(eye.y(), -1.0 - 1.0);  // heading +y: camera on the -y side
  EXPECT_GT(eye.z(), v.lookat.z());
}

TEST(RenderChaseCameraTest, SmoothingIsFirstOrderWithTheConfiguredTimeConstant) {
  ChaseCameraConfig config;
  config.smoothing_time_s = 0.5;
  auto cam = ChaseCamera::Create(config);
  ASSERT_TRUE(cam.ok());
  cam->Update({0.0, 0.0, 0.0}, 0.0, 0.0);
  // A unit step in x, integrated in small steps over one time constant, reaches 1 - 1/e.
  CameraView v;
  for (int k = 0; k < 100; ++k) v = cam->Update({1.0, 0.0, 0.0}, 0.0, 0.005);
  EXPECT_NEAR(v.lookat.x(), 1.0 - std::exp(-1.0), 1e-9);
  // Azimuth takes the short way round the ±180° seam.
  cam->Update({1.0, 0.0, 0.0}, M_PI - 0.1, 100.0);
  v = cam->Update({1.0, 0.0, 0.0}, -M_PI + 0.1, 0.1);
  EXPECT_GT(std::abs(v.azimuth_deg), 170.0);
}

TEST(RenderChaseCameraTest, RejectsBadConfig) {
  ChaseCameraConfig c;
  c.distance = 0.0;
  EXPECT_FALSE(ChaseCamera::Create(c).ok());
  c = ChaseCameraConfig{};
  c.elevation_deg = 10.0;
  EXPECT_FALSE(ChaseCamera::Create(c).ok());
  c = ChaseCameraConfig{};
  c.smoothing_time_s = -1.0;
  EXPECT_FALSE(ChaseCamera::Create(c).ok());
}

TEST(RenderTopDownViewTest, BoundsTouchTheLimitingImageEdge) {
  const int w = 640;
  const int h = 480;
  const double fovy = 45.0;
  // A wide room: the x extent limits the framing.
  const WorldBounds wide{{-1.0, 0.0}, {9.0, 4.0}};
  auto v = TopDownView(wide, static_cast<double>(w) / h, fovy, 0.0, 0.0);
  ASSERT_TRUE(v.ok()) << v.error();
  auto left = testing::Project({-1.0, 2.0, 0.0}, v->lookat, v->distance, v->azimuth_deg,
                               v->elevation_deg, fovy, w, h);
  auto right = testing::Project({9.0, 2.0, 0.0}, v->lookat, v->distance, v->azimuth_deg,
                                v->elevation_deg, fovy, w, h);
  auto top = testing::Project({4.0, 4.0, 0.0}, v->lookat, v->distance, v->azimuth_deg,
                              v->elevation_deg, fovy, w, h);
  ASSERT_TRUE(left && right && top);
  EXPECT_NEAR(left->x(), 0.0, 1e-6);
  EXPECT_NEAR(right->x(), w, 1e-6);
  EXPECT_GT(top->y(), 0.0);  // the y extent fits with room to spare
  EXPECT_LT(top->y(), h / 2.0);
  // A tall room: the y extent limits, with a margin.
  auto tall = TopDownView({{0.0, 0.0}, {2.0, 10.0}}, static_cast<double>(w) / h, fovy, 0.5);
  ASSERT_TRUE(tall.ok());
  auto far = testing::Project({1.0, 10.5, 0.0}, tall->lookat, tall->distance, tall->azimuth_deg,
                              tall->elevation_deg, fovy, w, h);
  ASSERT_TRUE(far);
  EXPECT_NEAR(far->y(), 0.0, 1e-6);
}

TEST(RenderTopDownViewTest, RejectsDegenerateInput) {
  EXPECT_FALSE(TopDownView({{0.0, 0.0}, {0.0, 1.0}}, 1.0, 45.0).ok());
  EXPECT_FALSE(TopDownView({{0.0, 0.0}, {1.0, 1.0}}, 0.0, 45.0).ok());
  EXPECT_FALSE(TopDownView({{0.0, 0.0}, {1.0, 1.0}}, 1.0, 180.0).ok());
}

}  // namespace
}  // namespace bipednav::sim::render
