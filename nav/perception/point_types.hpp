// Point containers shared by the perception stages. All clouds handed between stages are plain
// Eigen vectors (no PCL types in the public API); PCL is used internally where it does the job.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace bipednav::perception {

/// A list of 3-D points, metres. The frame is stated wherever a PointList is produced (after the
/// filters it is always the odometry frame: x forward, y left, z up).
using PointList = std::vector<Eigen::Vector3f>;

}  // namespace bipednav::perception
