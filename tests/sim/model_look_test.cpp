// The Digit model's outside (issue 19): its visual geoms are out of the sensors' ray group, so a
// LiDAR sweep and both depth cameras standing in an empty field see nothing of the robot, with
// every ray backend (no LiDAR return within 0.4 m even with the minimum range set to 0, no depth
// point nearer than the floor can be); casting the same rays against every geom group does hit the robot (so the check
// can fail). And the rendered robot is as tall and as wide as the model says: its silhouette in
// a straight side and front view, measured in metres through the camera, matches the top of the
// LiDAR housing and the span of the shoulders. With BIPEDNAV_MODEL_SNAPSHOTS=DIR the views are
// also written as PNGs (front, side, three-quarter), for looking at.
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "sim/render/offscreen_renderer.hpp"
#include "sim/render/png_io.hpp"
#include "sim/sensors/depth_camera_sim.hpp"
#include "sim/sensors/lidar_sim.hpp"
#include "sim/sensors/ray_caster_factory.hpp"
#include "sim/world/world.hpp"
#include "sim_test_util.hpp"

namespace bipednav::sim {
namespace {

using testing::kModelPath;

// Every geom group, nothing excluded: what a sensor would see if the robot were visible to it.
class AllGroupsCaster final : public RayCaster {
 public:
  AllGroupsCaster(const mjModel* m, const mjData* d) : RayCaster(1), m_(m), d_(d) {}
  void Cast(const std::vector<Ray>& rays, double max_range, std::vector<double>& ranges) override {
    ranges.assign(rays.size(), kNoHit);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      int geom = -1;
      const double r = mj_ray(m_, d_, rays[i].origin.data(), rays[i].direction.data(), nullptr, 1, -1, &geom);
      if (geom >= 0 && r >= 0.0 && r <= max_range) ranges[i] = r;
    }
  }

 private:
  const mjModel* m_;
  const mjData* d_;
};

class ModelLookTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    auto world = World::Create(testing::ScenarioFromYaml("name: field\nduration: 1\nrobot: {start: [0, 0, 0]}\n"
                                                         "goals: [{pose: [3, 0, 0]}]\n"),
                               kModelPath);
    ASSERT_TRUE(world.ok()) << world.error();
    world_ = std::move(*world);
    world_->SetRobotPose(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.0)), {});
    world_->Forward();
  }
  Eigen::Isometry3d Site(const char* name) const { return world_->SitePose(world_->SiteId(name)); }
  std::unique_ptr<World> world_;
};

double NearestLidarReturn(RayCaster& caster, const Eigen::Isometry3d& pose) {
  LidarConfig c;
  c.min_range = 0.0;
  c.range_noise_stddev = 0.0;
  auto lidar = LidarSim::Create(c, Eigen::Isometry3d::Identity(), 1);
  EXPECT_TRUE(lidar.ok());
  auto sweep = lidar->Advance(0.0, pose, lidar->period() + 1e-6, pose, caster);
  EXPECT_TRUE(sweep.has_value());
  double nearest = 1e9;
  for (const LidarPoint& p : sweep->points) nearest = std::min(nearest, p.position.cast<double>().norm());
  return nearest;
}

double NearestDepthPoint(RayCaster& caster, const Eigen::Isometry3d& pose) {
  DepthCameraConfig c;
  c.min_range = 1e-3;
  c.depth_noise_coeff = 0.0;
  auto camera = DepthCameraSim::Create("depth", c, Eigen::Isometry3d::Identity(), 1);
  EXPECT_TRUE(camera.ok());
  const DepthCloud cloud = camera->Capture(0.0, pose, caster);
  double nearest = 1e9;
  for (const Eigen::Vector3f& p : cloud.points) nearest = std::min(nearest, static_cast<double>(p.norm()));
  return nearest;
}

TEST_F(ModelLookTest, TheSensorsNeverSeeTheRobot) {
  AllGroupsCaster everything(world_->model(), world_->data());
  const Eigen::Isometry3d lidar = Site("lidar");
  for (const RayBackend backend : {RayBackend::kEmbree, RayBackend::kCulled, RayBackend::kMujoco}) {
    auto sensors = MakeRayCaster(backend, *world_, 1);
    ASSERT_TRUE(sensors.ok()) << sensors.error();
    EXPECT_GT(NearestLidarReturn(**sensors, lidar), 0.4) << ToString(backend) << ": the LiDAR sees the robot";
    // The pelvis cameras look 45 deg down from 0.975 m: the floor is at least 1.0 m away.
    for (const char* name : {"depth_front", "depth_rear"}) {
      EXPECT_GT(NearestDepthPoint(**sensors, Site(name)), 0.95) << ToString(backend) << ": " << name << " sees the robot";
    }
  }
  EXPECT_LT(NearestLidarReturn(everything, lidar), 0.4) << "control: the robot is in the beams' way";
  EXPECT_LT(NearestDepthPoint(everything, Site("depth_front")), 0.6) << "control: the legs are in view";
}

// Pixels that are not the plain background (the renderer's clear colour with no floor).
struct Silhouette {
  int top = -1, bottom = -1, left = -1, right = -1;
};

Silhouette Measure(const render::RgbImage& img) {
  Silhouette s;
  const auto bg = img.At(0, 0);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const auto c = img.At(x, y);
      if (std::abs(c[0] - bg[0]) + std::abs(c[1] - bg[1]) + std::abs(c[2] - bg[2]) < 12) continue;
      if (s.top < 0) s.top = y;
      s.bottom = y;
      s.left = s.left < 0 ? x : std::min(s.left, x);
      s.right = std::max(s.right, x);
    }
  }
  return s;
}

TEST_F(ModelLookTest, RenderedSilhouetteHasTheModelsHeightAndShoulderSpan) {
  // Render the robot alone (no floor: hide the world's group 0) in a near-orthographic view.
  render::RendererConfig rc;
  rc.width = 480;
  rc.height = 640;
  rc.fovy_deg = 6.0;
  auto renderer = render::OffscreenRenderer::Create(*world_->model(), rc);
  ASSERT_TRUE(renderer.ok()) << renderer.error();
  render::OffscreenRenderer& r = **renderer;
  r.options().geomgroup[0] = 0;
  const double distance = 20.0;
  ASSERT_TRUE(r.SetClipRange(distance - 3.0, distance + 3.0).ok());
  const double m_per_px = 2.0 * distance * std::tan(0.5 * 6.0 * M_PI / 180.0) / rc.height;
  const char* dir = std::getenv("BIPEDNAV_MODEL_SNAPSHOTS");
  struct View {
    const char* name;
    double azimuth;
  };
  for (const View& v : {View{"side", 90.0}, View{"front", 180.0}, View{"three_quarter", 135.0}}) {
    render::CameraView view;
    view.lookat = Eigen::Vector3d(0.0, 0.0, 0.78);
    view.distance = distance;
    view.azimuth_deg = v.azimuth;
    view.elevation_deg = v.azimuth == 135.0 ? -12.0 : 0.0;
    auto image = r.Render(*world_->data(), view);
    ASSERT_TRUE(image.ok()) << image.error();
    if (dir != nullptr) {
      ASSERT_TRUE(render::WritePng(std::string(dir) + "/digit_" + v.name + ".png", **image).ok());
    }
    if (v.azimuth == 135.0) continue;
    const Silhouette s = Measure(**image);
    ASSERT_GE(s.top, 0) << v.name << ": nothing rendered";
    // Heights against the image centre row (the lookat height).
    const double top_z = 0.78 + (0.5 * rc.height - s.top) * m_per_px;
    const double bottom_z = 0.78 - (s.bottom + 1 - 0.5 * rc.height) * m_per_px;
    EXPECT_NEAR(top_z, 1.0 + 0.475 + 0.036, 0.02) << v.name << ": the LiDAR housing's top";
    EXPECT_NEAR(bottom_z, 0.0, 0.02) << v.name << ": the soles";
    if (v.azimuth == 180.0) {  // the upper arms' outsides: shoulder at y = +-0.2, radius 0.046
      EXPECT_NEAR((s.right + 1 - s.left) * m_per_px, 2 * (0.2 + 0.046), 0.02) << "shoulder span";
    }
  }
}

}  // namespace
}  // namespace bipednav::sim
