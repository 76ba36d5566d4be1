// Planar projection of a 3-D base pose: x, y and the heading of the base x axis (world z up).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "nav/common/pose2d.hpp"

namespace bipednav {

inline Pose2D ToPose2D(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x_axis = pose.linear().col(0);
  return Pose2D{pose.translation().x(), pose.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

}  // namespace bipednav
