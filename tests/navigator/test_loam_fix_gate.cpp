// LoamFixGate: smooth fixes pass unchanged; a one-sweep jump is rejected and LOAM's later fixes
// are used as motion continued from the prediction (checked against hand-composed transforms).
#include <gtest/gtest.h>

#include <cmath>

#include "nav/common/planar_projection.hpp"
#include "nav/navigator/loam_fix_gate.hpp"

namespace bipednav::nav {
namespace {

Eigen::Isometry3d Pose(double x, double y, double yaw, double z = 1.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

TEST(LoamFixGate, SmoothFixesPassUnchanged) {
  LoamFixGate gate(0.3, 0.25);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Isometry3d fix = Pose(0.05 * k, 0.01 * std::sin(k), 0.002 * k);
    const Eigen::Isometry3d predicted = Pose(0.05 * k + 0.02, 0.0, 0.002 * k - 0.01);  // a few cm off
    const auto out = gate.Check(fix, predicted);
    ASSERT_TRUE(out.has_value()) << k;
    EXPECT_TRUE(out->isApprox(fix, 1e-12)) << k;
  }
  EXPECT_EQ(gate.rejected(), 0);
}

TEST(LoamFixGate, AJumpIsRejectedAndLaterMotionContinuesFromThePrediction) {
  LoamFixGate gate(0.3, 0.25);
  ASSERT_TRUE(gate.Check(Pose(2.0, 0.0, 0.0), Pose(2.0, 0.0, 0.0)).has_value());
  // LOAM snaps 1 m back and turns 0.5 rad while the robot walked on to (2.05, 0).
  EXPECT_FALSE(gate.Check(Pose(1.0, 0.5, 0.5), Pose(2.05, 0.0, 0.0)).has_value());
  EXPECT_EQ(gate.rejected(), 1);
  // LOAM then reports 0.1 m of forward motion in its (jumped) frame: along its heading 0.5.
  const Eigen::Isometry3d next = Pose(1.0, 0.5, 0.5) * Pose(0.1, 0.0, 0.0, 0.0);
  const auto out = gate.Check(next, Pose(2.15, 0.0, 0.0));
  ASSERT_TRUE(out.has_value());
  const Pose2D p = ToPose2D(*out);
  EXPECT_NEAR(p.x, 2.15, 1e-9);  // 0.1 m ahead of the re-anchored (2.05, 0), heading 0
  EXPECT_NEAR(p.y, 0.0, 1e-9);
  EXPECT_NEAR(p.yaw, 0.0, 1e-9);
  EXPECT_NEAR(out->translation().z(), 1.0, 1e-12) << "height kept";
}

TEST(LoamFixGate, YawJumpAloneIsRejectedAndNonPositiveGatesDisable) {
  LoamFixGate gate(0.3, 0.25);
  EXPECT_FALSE(gate.Check(Pose(0.0, 0.0, 0.4), Pose(0.0, 0.0, 0.0)).has_value());
  LoamFixGate off(0.0, 0.0);
  EXPECT_TRUE(off.Check(Pose(5.0, 5.0, 3.0), Pose(0.0, 0.0, 0.0)).has_value());
  EXPECT_EQ(off.rejected(), 0);
}

}  // namespace
}  // namespace bipednav::nav
