// What the navigation stack needs to know about the robot's body: sensor mounts and footprint.
// Filled from models/digit.urdf by sim/robot/urdf_robot_description (nav/ reads no files).
// Frames: all transforms are poses in the base (pelvis) frame, REP-103; metres.
#pragma once

#include <Eigen/Geometry>

namespace bipednav {

struct RobotDescription {
  Eigen::Isometry3d depth_front_in_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d depth_rear_in_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d lidar_in_base = Eigen::Isometry3d::Identity();
  double base_height = 1.0;        // base frame above the ground when standing, m
  double footprint_radius = 0.3;   // planar circle enclosing the robot's collision geometry, m
};

}  // namespace bipednav
