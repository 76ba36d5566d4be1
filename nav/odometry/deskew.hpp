// Motion compensation ("de-skewing") of a spinning LiDAR sweep, LOAM Sec. VI-A.
// The sensor is assumed to move with constant velocity during the sweep: with
// `motion` = T_start_end (the sensor pose at the sweep's end, expressed in the sensor frame at
// its first firing) and s = time_in_sweep / period, the sensor pose at a point's firing time is
// T_start_s = ScaleMotion(motion, s) (rotation vector and translation scaled by s), and the
// point is re-expressed in the sweep-END frame:  p_end = T_start_end^-1 * T_start_s * p.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "nav/common/sensor_data.hpp"
#include "nav/odometry/feature_set.hpp"

namespace bipednav::odometry {

/// De-skews feature points in place into the sweep-end frame. period > 0 (s).
void DeskewToEnd(const Eigen::Isometry3d& motion, double period, FeatureCloud* cloud);

/// De-skewed positions (sweep-end frame) of every point of a raw sweep, same order.
std::vector<Eigen::Vector3f> DeskewSweepToEnd(const LidarSweep& sweep, const Eigen::Isometry3d& motion);

/// Applies a rigid transform to every feature position in place.
void TransformCloud(const Eigen::Isometry3d& T, FeatureCloud* cloud);

}  // namespace bipednav::odometry
