// Registration of synthetic sweeps: a known rigid motion, degeneracy, moving obstacles.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/odometry/test_util.hpp"

namespace bipednav::odometry {
namespace {

using namespace testing;

// Two static sweeps (no motion during either) from poses related by a known transform.
struct PairResult {
  OdometryEstimate second;
  Eigen::Isometry3d truth;
};
PairResult RunPair(const Scene& scene, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                   LidarOdometryConfig config, const SweepOptions& opt = {}) {
  auto odo = LidarOdometry::Create(config);
  EXPECT_TRUE(odo.ok());
  odo->Process(CastSweep(scene, Static(a), 0.0, opt));
  PairResult r;
  r.second = odo->Process(CastSweep(scene, Static(b), 0.1, opt));
  r.truth = a.inverse() * b;
  return r;
}

TEST(Registration, RecoversKnownTransformFullResolution) {
  const Scene scene = Scene::Hall();
  const Eigen::Isometry3d a = Pose(0.5, 0.3, 1.5, 0.2);
  const Eigen::Isometry3d d = Pose(0.04, -0.02, 0.01, 0.03, 0.005, -0.004);
  for (const int interval : {1000, 1}) {  // mapping interval: the second sweep starts the map
    LidarOdometryConfig cfg;
    cfg.mapping_interval = interval;
    cfg.deskew = false;  // both sweeps are taken at rest
    const PairResult r = RunPair(scene, a, a * d, cfg);
    EXPECT_LT(TranslationError(r.second.sweep_motion, r.truth), 0.01) << interval;
    EXPECT_LT(RotationErrorDeg(r.second.sweep_motion, r.truth), 0.1) << interval;
    EXPECT_FALSE(r.second.degeneracy.degenerate) << r.second.degeneracy.reason;
  }
}

TEST(Registration, OpenFieldIsFlaggedDegenerate) {
  // Ground only, 1 cm range noise, walking slowly forward: x, y and yaw are unobservable.
  Scene field;
  field.planes.push_back(ScenePlane{Eigen::Vector3d::UnitZ(), 0.0});
  auto odo = LidarOdometry::Create({});
  int mapped = 0;
  for (int k = 0; k < 8; ++k) {
    SweepOptions o;
    o.range_noise_sigma = 0.01;
    o.seed = static_cast<std::uint64_t>(k);
    const OdometryEstimate e = odo->Process(CastSweep(field, Static(Pose(0.02 * k, 0, 1.5, 0)), 0.1 * k, o));
    if (k == 0) continue;  // the origin sweep has nothing to register to
    EXPECT_TRUE(e.degeneracy.degenerate) << k << " " << e.degeneracy.eigenvalues.transpose();
    // (Ground returns are no edge candidates, so scan-to-scan may also find too few features.)
    EXPECT_TRUE(e.degeneracy.reason.find("planar") != std::string::npos ||
                e.degeneracy.reason.find("few features") != std::string::npos)
        << e.degeneracy.reason;
    if (e.mapped) {
      ++mapped;
      EXPECT_GE(e.degeneracy.weak_directions, 3) << e.degeneracy.eigenvalues.transpose();
    }
  }
  EXPECT_GE(mapped, 1);
  // The same motion in the furnished room is well conditioned in the plane.
  LidarOdometryConfig cfg;
  cfg.deskew = false;
  const PairResult room = RunPair(Scene::FurnishedRoom(), Pose(0, 0, 1.5, 0), Pose(0.05, 0, 1.5, 0.02), cfg);
  EXPECT_FALSE(room.second.degeneracy.degenerate) << room.second.degeneracy.reason;
}

TEST(Registration, ImplausibleJumpIsRejectedOnceWithoutLockingMappingOut) {
  // At rest for four sweeps, then the sensor "teleports" 0.9 m (as a bad fix would look): the
  // first scan-to-map correction that large is rejected, the next one accepted (no lock-out).
  const Scene scene = Scene::Hall();
  LidarOdometryConfig cfg = ForestOdometry();  // the gates are off by default
  cfg.mapping_interval = 1;
  cfg.deskew = false;
  auto odo = LidarOdometry::Create(cfg);
  ASSERT_TRUE(odo.ok());
  for (int k = 0; k < 4; ++k) {
    const OdometryEstimate e = odo->Process(CastSweep(scene, Static(Pose(0, 0, 1.5, 0)), 0.1 * k, {}));
    EXPECT_FALSE(e.rejected_motion || e.rejected_mapping) << k;
  }
  const OdometryEstimate jump = odo->Process(CastSweep(scene, Static(Pose(0.9, 0, 1.5, 0)), 0.4, {}));
  std::printf("jump: x %.3f rejected motion %d mapping %d\n", jump.lidar_in_origin.translation().x(), jump.rejected_motion,
              jump.rejected_mapping);
  EXPECT_TRUE(jump.rejected_mapping);
  EXPECT_LT(jump.lidar_in_origin.translation().norm(), 0.5);
  const OdometryEstimate again = odo->Process(CastSweep(scene, Static(Pose(0.9, 0, 1.5, 0)), 0.5, {}));
  std::printf("again: x %.3f rejected motion %d mapping %d\n", again.lidar_in_origin.translation().x(), again.rejected_motion,
              again.rejected_mapping);
  EXPECT_FALSE(again.rejected_mapping);
  EXPECT_NEAR(again.lidar_in_origin.translation().x(), 0.9, 0.05);
}

TEST(Registration, ScanToScanJumpFallsBackToThePrediction) {
  // 0.3 m/s, then a sweep 0.3 m ahead of the constant-velocity prediction: the scan-to-scan
  // motion is replaced by the prediction (flagged), and scan-to-map still finds the pose.
  const Scene scene = Scene::Hall();
  LidarOdometryConfig cfg = ForestOdometry();  // the gates are off by default
  cfg.deskew = false;
  auto odo = LidarOdometry::Create(cfg);
  ASSERT_TRUE(odo.ok());
  for (int k = 0; k < 4; ++k) {
    const OdometryEstimate e = odo->Process(CastSweep(scene, Static(Pose(0.03 * k, 0, 1.5, 0)), 0.1 * k, {}));
    EXPECT_FALSE(e.rejected_motion) << k;
  }
  const OdometryEstimate e = odo->Process(CastSweep(scene, Static(Pose(0.42, 0, 1.5, 0)), 0.4, {}));
  EXPECT_TRUE(e.rejected_motion);
  EXPECT_NEAR(e.sweep_motion.translation().x(), e.mapped ? 0.33 : 0.03, 0.03);
}

TEST(Registration, EmptySweepReportsFewFeatures) {
  auto odo = LidarOdometry::Create({});
  odo->Process(LidarSweep{});
  LidarSweep empty;
  empty.stamp = 0.1;
  const OdometryEstimate e = odo->Process(empty);
  EXPECT_TRUE(e.degeneracy.degenerate);
  EXPECT_NE(e.degeneracy.reason.find("few features"), std::string::npos);
  EXPECT_TRUE(e.lidar_in_origin.matrix().allFinite());
}

// A robot at rest while a tall box crosses the view 2 m ahead at 1 m/s.
double MovingObstacleError(RobustKernel kernel) {
  Scene scene = Scene::FurnishedRoom();
  scene.boxes.push_back(SceneBox{{2.0, -1.6}, {0.6, 0.6}, 0.0, 0.0, 1.9, {0.0, 1.0}});
  LidarOdometryConfig cfg;
  cfg.scan_to_scan.lm.kernel = kernel;
  cfg.scan_to_map.lm.kernel = kernel;
  auto odo = LidarOdometry::Create(cfg);
  const Eigen::Isometry3d pose = Pose(0.0, 0.0, 1.5, 0.0);
  SweepOptions o;
  o.columns = 900;
  double worst = 0.0;
  for (int k = 0; k < 30; ++k) {
    const OdometryEstimate e = odo->Process(CastSweep(scene, Static(pose), 0.1 * k, o));
    worst = std::max(worst, TranslationError(e.lidar_in_origin, Eigen::Isometry3d::Identity()) +
                                0.01 * RotationErrorDeg(e.lidar_in_origin, Eigen::Isometry3d::Identity()));
  }
  return worst;
}

TEST(Registration, MovingObstacleDoesNotPullTheEstimate) {
  const double robust = MovingObstacleError(RobustKernel::kCauchy);
  const double plain = MovingObstacleError(RobustKernel::kNone);
  std::printf("moving obstacle: worst error robust %.4f, least squares %.4f\n", robust, plain);
  EXPECT_LT(robust, 0.04);  // m (+ 1 cm per degree), while the box moves 3 m
  EXPECT_LT(robust, 0.5 * plain);
}

TEST(Registration, ScanToMapKeepsKnownTransform) {
  // Sweeps at a, a*d, a*d: the third is refined against the map (started by the second).
  const Scene scene = Scene::Hall();
  const Eigen::Isometry3d a = Pose(0.5, 0.3, 1.5, 0.2);
  const Eigen::Isometry3d d = Pose(0.04, -0.02, 0.01, 0.03, 0.005, -0.004);
  LidarOdometryConfig cfg;
  cfg.mapping_interval = 1;
  cfg.deskew = false;
  auto odo = LidarOdometry::Create(cfg);
  odo->Process(CastSweep(scene, Static(a), 0.0, {}));
  odo->Process(CastSweep(scene, Static(a * d), 0.1, {}));
  const OdometryEstimate e = odo->Process(CastSweep(scene, Static(a * d), 0.2, {}));
  EXPECT_TRUE(e.mapped);
  EXPECT_LT(TranslationError(e.lidar_in_origin, d), 0.01);
  EXPECT_LT(RotationErrorDeg(e.lidar_in_origin, d), 0.1);
  EXPECT_GT(e.map_planes, 500u);
}

}  // namespace
}  // namespace bipednav::odometry
