// Sensor frames exchanged between the simulator (or a real robot driver) and the navigation stack.
// Units: metres and seconds (sim time). Points are expressed in the sensor's own frame:
//   LiDAR: x forward, y left, z up (Velodyne convention);
//   depth camera: x forward (optical axis), y left, z up — i.e. already rotated from the optical
//   (z-forward) convention into a REP-103 body-like frame, so one transform serves all sensors.
// `sensor_to_base` is the sensor's pose in the robot base (pelvis) frame.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace bipednav {

/// One LiDAR return. `time_in_sweep` is seconds since the sweep's first firing (0 … sweep period).
struct LidarPoint {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // sensor frame at the firing instant, m
  std::uint16_t ring = 0;                              // 0 = lowest beam (-15 deg for a VLP-16)
  float time_in_sweep = 0.0f;                          // s
};

/// One full 360-degree sweep of a spinning LiDAR. Points are ordered by firing time.
/// Each point is expressed in the sensor frame *at its own firing time* (the sweep is skewed by
/// the robot's motion exactly as a real spinning LiDAR's is).
struct LidarSweep {
  double stamp = 0.0;        // sim time of the first firing, s
  double period = 0.1;       // sweep duration, s
  int num_rings = 16;
  Eigen::Isometry3d sensor_to_base = Eigen::Isometry3d::Identity();
  std::vector<LidarPoint> points;
};

/// One depth camera frame turned into a point cloud (valid pixels only).
struct DepthCloud {
  std::string sensor_name;   // "depth_front" / "depth_rear"
  double stamp = 0.0;        // s
  Eigen::Isometry3d sensor_to_base = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3f> points;  // sensor frame, m
  int width = 0;             // image size the cloud came from (points.size() <= width*height)
  int height = 0;
  // Optional, aligned with `points`: the row-major pixel index v * width + u each point came
  // from. Empty when unknown; image-space filters (perception/depth_median_filter.hpp) need it.
  std::vector<std::int32_t> pixels;
};

}  // namespace bipednav
