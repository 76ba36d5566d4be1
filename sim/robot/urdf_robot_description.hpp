// Reads the robot description (sensor mounts, footprint, base height) from a URDF with urdfdom.
// Expected links: base, base_footprint (its collision cylinder's radius is the footprint radius;
// its offset below base is the base height), depth_front, depth_rear, lidar.
#pragma once

#include <string>

#include "nav/common/result.hpp"
#include "nav/common/robot_description.hpp"

namespace bipednav::sim {

Result<RobotDescription> LoadRobotDescription(const std::string& urdf_path);

/// Pose of `link` in the `base` link frame, composing fixed and zero-position joint origins.
Result<Eigen::Isometry3d> LinkPoseInBase(const std::string& urdf_path, const std::string& link);

}  // namespace bipednav::sim
