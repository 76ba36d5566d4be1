#include "sim/digit_link/world_alignment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/digit_link/agility_messages.hpp"

namespace bipednav::sim {
namespace {

double Yaw(const Eigen::Isometry3d& p) { return std::atan2(p.linear()(1, 0), p.linear()(0, 0)); }

TEST(WorldAlignment, MapsTheFirstReportedPoseOntoTheScenarioStart) {
  const Eigen::Isometry3d initial = agility::PoseFromRpyXyz(0.02, -0.01, 2.0, 3.0, -4.0, 1.01);
  const Pose2D start{0.5, 0.5, 0.3};
  const Eigen::Isometry3d t = ScenarioFromRobotWorld(initial, start);
  const Eigen::Isometry3d mapped = t * initial;
  EXPECT_NEAR(mapped.translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(mapped.translation().y(), 0.5, 1e-12);
  EXPECT_NEAR(mapped.translation().z(), 1.01, 1e-12);  // height kept
  EXPECT_NEAR(AngleDiff(Yaw(mapped), 0.3), 0.0, 1e-12);
  // A later pose 1 m ahead of the robot (body x) stays 1 m ahead of it in the scenario frame.
  Eigen::Isometry3d ahead = initial;
  ahead.translation() += initial.linear().col(0) * 1.0;
  const Eigen::Vector3d a = (t * ahead).translation();
  EXPECT_NEAR(a.x(), 0.5 + std::cos(0.3) * std::cos(-0.01), 1e-9);
  EXPECT_NEAR(a.y(), 0.5 + std::sin(0.3) * std::cos(-0.01), 1e-9);
}

TEST(WorldAlignment, IdentityWhenTheFramesAlreadyAgree) {
  const Eigen::Isometry3d initial = agility::PoseFromRpyXyz(0, 0, 0.7, 1.0, 2.0, 1.0);
  const Eigen::Isometry3d t = ScenarioFromRobotWorld(initial, Pose2D{1.0, 2.0, 0.7});
  EXPECT_TRUE(t.matrix().isApprox(Eigen::Matrix4d::Identity(), 1e-12));
}

}  // namespace
}  // namespace bipednav::sim
