// Aligning the robot's own world frame with the scenario's world frame.
//
// Agility's `special-frame: world` starts wherever the robot (or Agility's simulator) booted, so
// poses reported by DigitLink are expressed in a frame unrelated to the scenario file's. For
// simulation in the loop the run places the robot at the scenario's `robot.start` and keeps a
// fixed planar transform T (scenario ← robot world) chosen so that the first reported pose maps
// onto that start:  T * reported_initial = start (in x, y and yaw; z, roll and pitch are kept).
// Commands need no conversion: they are body-frame twists.
#pragma once

#include <Eigen/Geometry>

#include "nav/common/pose2d.hpp"

namespace bipednav::sim {

/// The planar transform T (rotation about z plus an xy translation) with
/// T * reported_initial == start in x, y, yaw.
Eigen::Isometry3d ScenarioFromRobotWorld(const Eigen::Isometry3d& reported_initial, const Pose2D& start);

}  // namespace bipednav::sim
