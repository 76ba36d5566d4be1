#include "sim/digit_link/world_alignment.hpp"

#include <cmath>

namespace bipednav::sim {

Eigen::Isometry3d ScenarioFromRobotWorld(const Eigen::Isometry3d& reported_initial, const Pose2D& start) {
  const Eigen::Matrix3d& r = reported_initial.linear();
  const double reported_yaw = std::atan2(r(1, 0), r(0, 0));
  const double rotation = start.yaw - reported_yaw;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(rotation, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d rotated = t.linear() * reported_initial.translation();
  t.translation() = Eigen::Vector3d(start.x - rotated.x(), start.y - rotated.y(), 0.0);
  return t;
}

}  // namespace bipednav::sim
