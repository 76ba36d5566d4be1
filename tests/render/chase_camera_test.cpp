// The chase camera keeps the robot in sight (issue 19): on a route along a wall, with a tall box
// and the wall behind the start and a left turn at the far wall (tests/render/scenarios/
// along_wall.yaml), the straight line from the robot to the eye never crosses a wall or an
// obstacle, checked against the scenario's boxes analytically (slab test, not ray casting), and
// the eye never jumps between frames. Without the line-of-sight check the same route does put
// walls in the way (so the check can fail).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sim/render/chase_camera.hpp"
#include "sim/render/ray_clearance.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_xml.hpp"

namespace bipednav::sim::render {
namespace {

struct Box3 {
  Eigen::Vector3d min, max;
};

// The scenario's walls and (axis-aligned, static) boxes as solids.
std::vector<Box3> Solids(const Scenario& s) {
  std::vector<Box3> out;
  const double t = kWallThickness, h = kWallHeight;
  const Eigen::Vector2d lo = s.walls->min, hi = s.walls->max;
  out.push_back({{lo.x() - t, lo.y() - t, 0}, {lo.x(), hi.y() + t, h}});
  out.push_back({{hi.x(), lo.y() - t, 0}, {hi.x() + t, hi.y() + t, h}});
  out.push_back({{lo.x() - t, lo.y() - t, 0}, {hi.x() + t, lo.y(), h}});
  out.push_back({{lo.x() - t, hi.y(), 0}, {hi.x() + t, hi.y() + t, h}});
  for (const Obstacle& o : s.obstacles) {
    const Eigen::Vector2d half = 0.5 * o.size;
    out.push_back({{o.xy.x() - half.x(), o.xy.y() - half.y(), 0}, {o.xy.x() + half.x(), o.xy.y() + half.y(), o.height}});
  }
  return out;
}

// Whether the segment a-b passes through the box (slab method).
bool SegmentHitsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Box3& box) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d d = b - a;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (a[i] < box.min[i] || a[i] > box.max[i]) return false;
      continue;
    }
    double lo = (box.min[i] - a[i]) / d[i], hi = (box.max[i] - a[i]) / d[i];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return true;
}

struct RoutePose {
  Eigen::Vector2d xy;
  double yaw;
};

// East along the south wall at 0.6 m/s, a left turn in place at 0.8 rad/s, then north; 30 fps.
std::vector<RoutePose> Route() {
  std::vector<RoutePose> out;
  const double dt = 1.0 / 30.0;
  for (double x = 1.5; x < 7.3; x += 0.6 * dt) out.push_back({{x, 0.6}, 0.0});
  for (double yaw = 0.0; yaw < M_PI / 2; yaw += 0.8 * dt) out.push_back({{7.3, 0.6}, yaw});
  for (double y = 0.6; y < 4.2; y += 0.6 * dt) out.push_back({{7.3, y}, M_PI / 2});
  return out;
}

struct Flight {
  int blocked_frames = 0;      // analytic truth: a solid between the lookat point and the eye
  double max_step_m = 0.0;     // largest eye motion between consecutive frames
  int guard_cuts = 0;          // frames where the camera's last guard had to cut in
  double highest_eye_m = 0.0;  // z
  double closest_m = 1e9;      // smallest boom length
};

Flight Fly(bool keep_line_of_sight) {
  auto scenario = LoadScenario("tests/render/scenarios/along_wall.yaml");
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  auto world = World::Create(*scenario, "models/digit.xml");
  EXPECT_TRUE(world.ok()) << world.error();
  auto camera = ChaseCamera::Create(ChaseCameraConfig{});
  EXPECT_TRUE(camera.ok());
  const std::vector<Box3> solids = Solids(*scenario);
  const ClearDistance clear = RayCastClearance((*world)->model(), (*world)->data());
  Flight f;
  Eigen::Vector3d last_eye = Eigen::Vector3d::Zero();
  bool first = true;
  for (const RoutePose& p : Route()) {
    (*world)->SetRobotPose(Eigen::Translation3d(p.xy.x(), p.xy.y(), 1.0) * Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()), {});
    (*world)->Forward();
    const CameraView v = camera->Update(Eigen::Vector3d(p.xy.x(), p.xy.y(), 1.0), p.yaw, 1.0 / 30.0,
                                        keep_line_of_sight ? clear : ClearDistance{});
    const Eigen::Vector3d eye = camera->eye();
    for (const Box3& b : solids) f.blocked_frames += SegmentHitsBox(v.lookat, eye, b);
    if (!first) f.max_step_m = std::max(f.max_step_m, (eye - last_eye).norm());
    f.highest_eye_m = std::max(f.highest_eye_m, eye.z());
    f.closest_m = std::min(f.closest_m, v.distance);
    last_eye = eye;
    first = false;
  }
  f.guard_cuts = camera->blocked_frames();
  return f;
}

TEST(ChaseCameraLineOfSight, AlongAWallNothingIsEverBetweenTheCameraAndTheRobot) {
  const Flight f = Fly(true);
  EXPECT_EQ(f.blocked_frames, 0);
  EXPECT_EQ(f.guard_cuts, 0) << "the camera had to jump in front of a hit";
  // 0.2 m per frame at 30 fps is 6 m/s: a glide, never a cut.
  EXPECT_LT(f.max_step_m, 0.2);
  std::printf("eye: max step %.3f m/frame, highest %.2f m, closest boom %.2f m\n", f.max_step_m, f.highest_eye_m, f.closest_m);
}

TEST(ChaseCameraLineOfSight, WithoutTheCheckTheWallsGetInTheWay) {
  const Flight f = Fly(false);
  EXPECT_GT(f.blocked_frames, 30);
}

TEST(ChaseCameraLineOfSight, RejectsBadLineOfSightSettings) {
  ChaseCameraConfig c;
  c.min_distance = 0.0;
  EXPECT_FALSE(ChaseCamera::Create(c).ok());
  c = ChaseCameraConfig{};
  c.max_elevation_deg = -95.0;
  EXPECT_FALSE(ChaseCamera::Create(c).ok());
  c = ChaseCameraConfig{};
  c.max_distance_rate_mps = 0.0;
  EXPECT_FALSE(ChaseCamera::Create(c).ok());
}

}  // namespace
}  // namespace bipednav::sim::render
