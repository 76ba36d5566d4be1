// Sensors against analytic geometry: ray-plane, ray-cylinder and ray-box distances for every ray
// backend (noise off, 1e-9 m), and each backend against mj_ray on every ray (1e-9 m); VLP-16 ring elevations and azimuth step; the depth image spans its field of view; the
// robot never sees itself; one seed gives bit-identical clouds, whatever the thread count.
#include <cmath>
#include <limits>
#include <random>

#include "sim/core/simulation.hpp"
#include "sim/sensors/mujoco_ray_caster.hpp"
#include "sim/walker/standin_walker.hpp"
#include "backend_params.hpp"
#include "sim_test_util.hpp"

namespace bipednav::sim {
namespace {

using testing::kModelPath;
using testing::ScenarioFromYaml;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Independent analytic reference: nearest hit of a ray with the floor z = 0, a vertical cylinder
// (centre c, radius r, height h) and an upright box (centre, half sizes, yaw, height).
double RayFloor(const Eigen::Vector3d& o, const Eigen::Vector3d& d) { return d.z() < 0 ? -o.z() / d.z() : kInf; }

double RayCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, Eigen::Vector2d c, double r, double h) {
  const Eigen::Vector2d p = o.head<2>() - c, v = d.head<2>();
  const double a = v.squaredNorm(), b = 2 * p.dot(v), cc = p.squaredNorm() - r * r;
  double best = kInf;
  if (a > 1e-12 && b * b - 4 * a * cc >= 0) {
    const double t = (-b - std::sqrt(b * b - 4 * a * cc)) / (2 * a);
    const double z = o.z() + t * d.z();
    if (t > 0 && z >= 0 && z <= h) best = t;
  }
  if (std::abs(d.z()) > 1e-12) {  // top cap
    const double t = (h - o.z()) / d.z();
    if (t > 0 && (o.head<2>() + t * v - c).norm() <= r) best = std::min(best, t);
  }
  return best;
}

double RayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, Eigen::Vector2d c, Eigen::Vector2d half, double yaw,
              double h) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d lo = R.transpose() * (o - Eigen::Vector3d(c.x(), c.y(), h / 2));
  const Eigen::Vector3d ld = R.transpose() * d;
  const Eigen::Vector3d hs(half.x(), half.y(), h / 2);
  double t0 = -kInf, t1 = kInf;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(ld[i]) < 1e-12) {
      if (std::abs(lo[i]) > hs[i]) return kInf;
      continue;
    }
    double a = (-hs[i] - lo[i]) / ld[i], b = (hs[i] - lo[i]) / ld[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return (t0 <= t1 && t0 > 0) ? t0 : kInf;
}

constexpr const char* kTestWorld = R"(
name: sensor_geometry
duration: 10
world:
  obstacles:
    - {shape: cylinder, xy: [3.0, 0.0], radius: 0.5, height: 2.0}
    - {shape: box, xy: [0.0, 3.0], size: [1.0, 2.0], height: 1.0, yaw: 0.3}
robot: {start: [0.0, 0.0, 0.0]}
goals: [{time: 0, pose: [-3.0, -3.0, 0.0]}]
)";

SimulationConfig NoNoise() {
  SimulationConfig c;
  c.robot_mjcf = kModelPath;
  c.sensors.lidar.range_noise_stddev = 0.0;
  c.sensors.depth_front.depth_noise_coeff = 0.0;
  c.sensors.depth_rear.depth_noise_coeff = 0.0;
  return c;
}

std::unique_ptr<Simulation> MakeSim(const Scenario& s, const SimulationConfig& c,
                                    const StandInWalkerConfig& wc = StandInWalkerConfig{}) {
  auto walker = StandInWalker::Create(wc, s.robot.start, 0.0);
  EXPECT_TRUE(walker.ok());
  auto sim = Simulation::Create(s, c, std::make_unique<StandInWalker>(*walker));
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error());
  return sim.ok() ? std::move(*sim) : nullptr;
}

class SensorsTest : public testing::MujocoTest {};

// Every ray backend (the default embree, culled, mujoco) against the analytic scene, and against
// mj_ray itself within the backends' stated bound (1e-9 m; ray_caster_factory.hpp).
class RayBackendTest : public testing::MujocoTest, public ::testing::WithParamInterface<RayBackend> {};

std::unique_ptr<RayCaster> MakeCaster(RayBackend backend, const World& world, int threads) {
  auto caster = MakeRayCaster(backend, world, threads);
  EXPECT_TRUE(caster.ok()) << (caster.ok() ? "" : caster.error());
  return caster.ok() ? std::move(*caster) : nullptr;
}

TEST_P(RayBackendTest, MatchesAnalyticPlaneCylinderAndBox) {
  const Scenario s = ScenarioFromYaml(kTestWorld);
  auto sim = MakeSim(s, NoNoise());
  ASSERT_TRUE(sim);
  auto caster = MakeCaster(GetParam(), sim->world(), 2);
  ASSERT_TRUE(caster);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Ray> rays;
  std::vector<double> truth;
  for (int i = 0; i < 4000; ++i) {
    // origins away from the robot (which the caster must not see anyway)
    const Eigen::Vector3d o(1.5 + 0.3 * u(rng), 1.2 + 0.3 * u(rng), 0.5 + 0.4 * (u(rng) + 1.0));
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double t = std::min({RayFloor(o, d), RayCylinder(o, d, {3.0, 0.0}, 0.5, 2.0),
                               RayBox(o, d, {0.0, 3.0}, {0.5, 1.0}, 0.3, 1.0)});
    rays.push_back(Ray{o, d});
    truth.push_back(t);
  }
  std::vector<double> ranges;
  caster->Cast(rays, 100.0, ranges);
  ASSERT_EQ(ranges.size(), rays.size());
  int hits = 0, cyl_or_box = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (truth[i] > 100.0) {
      EXPECT_EQ(ranges[i], kNoHit) << i;
      continue;
    }
    ++hits;
    if (truth[i] < RayFloor(rays[i].origin, rays[i].direction) - 1e-9) ++cyl_or_box;
    EXPECT_NEAR(ranges[i], truth[i], 1e-9) << "ray " << i;
  }
  EXPECT_GT(hits, 1500);
  EXPECT_GT(cyl_or_box, 150);  // the obstacles really were tested, not just the floor
}

TEST_P(RayBackendTest, MatchesMjRayOnEveryRay) {
  const Scenario s = ScenarioFromYaml(kTestWorld);
  auto sim = MakeSim(s, NoNoise());
  ASSERT_TRUE(sim);
  MujocoRayCaster reference(sim->world().model(), sim->world().data(), 1);
  auto caster = MakeCaster(GetParam(), sim->world(), 2);
  ASSERT_TRUE(caster);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Ray> rays;
  const Eigen::Vector3d o = sim->world().SitePose(sim->world().SiteId("lidar")).translation();
  for (int i = 0; i < 20000; ++i) rays.push_back(Ray{o, Eigen::Vector3d(u(rng), u(rng), 0.4 * u(rng)).normalized()});
  std::vector<double> a, b;
  reference.Cast(rays, 30.0, a);
  caster->Cast(rays, 30.0, b);
  int hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(a[i] == kNoHit, b[i] == kNoHit) << "ray " << i;
    if (a[i] != kNoHit) {
      ++hits;
      EXPECT_NEAR(a[i], b[i], 1e-9) << "ray " << i;
    }
  }
  EXPECT_GT(hits, 5000);
}

INSTANTIATE_TEST_SUITE_P(AllBackends, RayBackendTest,
                         testing::kAllRayBackends, testing::RayBackendName);

TEST_F(SensorsTest, LidarRingsAzimuthAndTiming) {
  const Scenario s = ScenarioFromYaml(kTestWorld);
  SimulationConfig c = NoNoise();
  auto sim = MakeSim(s, c);
  ASSERT_TRUE(sim);
  auto lidar = LidarSim::Create(c.sensors.lidar, Eigen::Isometry3d::Identity(), 1);
  ASSERT_TRUE(lidar.ok());
  EXPECT_EQ(lidar->columns(), 1800);
  for (int r = 0; r < 16; ++r) {
    const double el = std::asin(lidar->BeamDirection(r, 0).z()) * 180.0 / M_PI;
    EXPECT_NEAR(el, -15.0 + 2.0 * r, 1e-9);
  }
  const double az0 = std::atan2(lidar->BeamDirection(0, 0).y(), lidar->BeamDirection(0, 0).x());
  const double az1 = std::atan2(lidar->BeamDirection(0, 1).y(), lidar->BeamDirection(0, 1).x());
  EXPECT_NEAR(std::abs(az1 - az0) * 180.0 / M_PI, 0.2, 1e-9);

  std::optional<LidarSweep> sweep;
  for (int k = 0; k < 30 && !sweep; ++k) sweep = sim->Step(Twist2D{}).lidar;
  ASSERT_TRUE(sweep);
  EXPECT_DOUBLE_EQ(sweep->stamp, 0.0);
  ASSERT_GT(sweep->points.size(), 1000u);
  float last_t = 0.0f;
  for (const LidarPoint& p : sweep->points) {
    EXPECT_LT(p.ring, 16);
    EXPECT_GE(p.time_in_sweep, last_t);  // ordered by firing time
    EXPECT_LT(p.time_in_sweep, 0.1f);
    last_t = p.time_in_sweep;
  }
}

TEST_F(SensorsTest, StaticLidarPointsLieOnTheAnalyticScene) {
  const Scenario s = ScenarioFromYaml(kTestWorld);
  StandInWalkerConfig still;  // no gait sway: the sensor pose is the same for the whole sweep
  still.gait.sway_amplitude = still.gait.bob_amplitude = still.gait.roll_amplitude = 0.0;
  auto sim = MakeSim(s, NoNoise(), still);
  ASSERT_TRUE(sim);
  std::optional<LidarSweep> sweep;
  for (int k = 0; k < 30 && !sweep; ++k) sweep = sim->Step(Twist2D{}).lidar;
  ASSERT_TRUE(sweep);
  const Eigen::Isometry3d pose = sim->world().SitePose(sim->world().SiteId("lidar"));
  int near = 0;
  for (const LidarPoint& p : sweep->points) {
    const Eigen::Vector3d local = p.position.cast<double>();
    const Eigen::Vector3d d = pose.linear() * local.normalized();
    const double t = std::min({RayFloor(pose.translation(), d), RayCylinder(pose.translation(), d, {3.0, 0.0}, 0.5, 2.0),
                               RayBox(pose.translation(), d, {0.0, 3.0}, {0.5, 1.0}, 0.3, 1.0)});
    EXPECT_NEAR(local.norm(), t, 1e-3);
    ++near;
  }
  EXPECT_GT(near, 10000);
}

TEST_F(SensorsTest, DepthImageSpansFieldOfViewAndSeesOnlyTheWorld) {
  const Scenario s = ScenarioFromYaml(R"(
name: open_field
duration: 10
robot: {start: [0.0, 0.0, 0.0]}
goals: [{time: 0, pose: [3.0, 0.0, 0.0]}]
)");
  SimulationConfig c = NoNoise();
  auto sim = MakeSim(s, c);
  ASSERT_TRUE(sim);
  auto cam = DepthCameraSim::Create("depth_front", c.sensors.depth_front, Eigen::Isometry3d::Identity(), 1);
  ASSERT_TRUE(cam.ok());
  const int w = c.sensors.depth_front.width, h = c.sensors.depth_front.height;
  const Eigen::Vector3d left = cam->PixelDirection(0, h / 2), right = cam->PixelDirection(w - 1, h / 2);
  const Eigen::Vector3d top = cam->PixelDirection(w / 2, 0), bottom = cam->PixelDirection(w / 2, h - 1);
  const double half_px_h = 0.5 * 87.0 / w, half_px_v = 0.5 * 58.0 / h;
  EXPECT_NEAR(std::atan2(left.y(), left.x()) * 180 / M_PI, 43.5, 2 * half_px_h);
  EXPECT_NEAR(std::atan2(right.y(), right.x()) * 180 / M_PI, -43.5, 2 * half_px_h);
  EXPECT_NEAR(std::atan2(top.z(), top.x()) * 180 / M_PI, 29.0, 2 * half_px_v);
  EXPECT_NEAR(std::atan2(bottom.z(), bottom.x()) * 180 / M_PI, -29.0, 2 * half_px_v);

  // Open field: every point of both cameras and the LiDAR is on the floor, so none is the robot.
  std::vector<DepthCloud> frames;
  std::optional<LidarSweep> sweep;
  for (int k = 0; k < 30; ++k) {
    SensorOutput out = sim->Step(Twist2D{0.3, 0.0, 0.0});
    for (auto& f : out.depth) frames.push_back(std::move(f));
    if (out.lidar) sweep = out.lidar;
  }
  ASSERT_GE(frames.size(), 2u);
  const mjModel* m = sim->world().model();
  for (const DepthCloud& f : frames) {
    ASSERT_GT(f.points.size(), 0.9 * w * h) << f.sensor_name;  // 45 deg down: almost all pixels see the floor
    // Reconstruct world points with the camera pose at capture time (the last step's pose is
    // within one step of it: check z against the floor with a loose bound, then exactly below).
    const BaseState gt = sim->ControllerState();
    const int site = sim->world().SiteId(f.sensor_name);
    const Eigen::Isometry3d cam_in_world = gt.base_in_world * SiteInBase(m, site);
    double max_abs_z = 0.0;
    for (const auto& p : f.points) max_abs_z = std::max(max_abs_z, std::abs((cam_in_world * p.cast<double>()).z()));
    EXPECT_LT(max_abs_z, 0.15) << f.sensor_name << ": a point off the floor (the robot's own body?)";
  }
  ASSERT_TRUE(sweep);
  for (const LidarPoint& p : sweep->points) EXPECT_GT(p.position.norm(), 4.0);  // lowest ring meets the floor at ~5.5 m
}

TEST_F(SensorsTest, DepthPointsOnTheFloorAreExactWithNoiseOff) {
  const Scenario s = ScenarioFromYaml(R"(
name: open_field
duration: 10
robot: {start: [0.0, 0.0, 0.0]}
goals: [{time: 0, pose: [3.0, 0.0, 0.0]}]
)");
  auto sim = MakeSim(s, NoNoise());
  ASSERT_TRUE(sim);
  SensorOutput out = sim->Step(Twist2D{});  // first frames fire at the first step
  ASSERT_EQ(out.depth.size(), 2u);
  const mjModel* m = sim->world().model();
  for (const DepthCloud& f : out.depth) {
    const Eigen::Isometry3d cam = sim->world().SitePose(sim->world().SiteId(f.sensor_name));
    EXPECT_TRUE(cam.isApprox(sim->ControllerState().base_in_world * SiteInBase(m, sim->world().SiteId(f.sensor_name)), 1e-9));
    for (const auto& p : f.points) EXPECT_NEAR((cam * p.cast<double>()).z(), 0.0, 1e-3);
  }
}

std::vector<float> SensorValues(std::uint64_t seed, int threads, int width = 106, int height = 60) {
  Scenario s = ScenarioFromYaml(kTestWorld);
  s.seed = seed;
  SimulationConfig c;
  c.robot_mjcf = kModelPath;
  c.sensors.ray_threads = threads;
  for (DepthCameraConfig* d : {&c.sensors.depth_front, &c.sensors.depth_rear}) {
    d->width = width;
    d->height = height;
  }
  auto sim = MakeSim(s, c);
  std::vector<float> values;
  for (int k = 0; k < 25; ++k) {
    SensorOutput out = sim->Step(Twist2D{0.4, 0.0, 0.2});
    if (out.lidar) {
      for (const auto& p : out.lidar->points) values.insert(values.end(), {p.position.x(), p.position.y(), p.position.z(), p.time_in_sweep});
    }
    for (const auto& f : out.depth) {
      for (std::size_t i = 0; i < f.points.size(); ++i) {
        values.insert(values.end(), {f.points[i].x(), f.points[i].y(), f.points[i].z(), static_cast<float>(f.pixels[i])});
      }
    }
  }
  return values;
}

TEST_F(SensorsTest, SameSeedGivesIdenticalCloudsAndAnotherSeedDiffers) {
  const auto a = SensorValues(7, 0), b = SensorValues(7, 0), c = SensorValues(8, 0);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// The sensors' work is split over the caster's threads (depth rows draw their noise from their
// own streams): any thread count gives the same data, bit for bit. 212 x 120 images have enough
// rows for the pool to split them.
TEST_F(SensorsTest, ThreadCountDoesNotChangeAnyPointOrNoiseDraw) {
  const auto one = SensorValues(3, 1, 212, 120), two = SensorValues(3, 2, 212, 120), three = SensorValues(3, 3, 212, 120);
  ASSERT_GT(one.size(), 100000u);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, three);
}

}  // namespace
}  // namespace bipednav::sim
