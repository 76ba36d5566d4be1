// LOAM feature clouds of one sweep (Zhang & Singh, "LOAM: Lidar Odometry and Mapping in
// Real-time", Sec. V-A): sharp (edge) and flat (planar) points, plus the larger "less sharp" and
// "less flat" sets that serve as the target of the next sweep's matching and of the map.
// Frame: the LiDAR frame (x forward, y left, z up); before de-skewing each point is in the
// sensor frame at its own firing time, after de-skewing all are in the sweep-end frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace bipednav::odometry {

struct FeaturePoint {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // m
  std::uint16_t ring = 0;                              // laser index, 0 = lowest
  float time_in_sweep = 0.0f;                          // s since the sweep's first firing
};

using FeatureCloud = std::vector<FeaturePoint>;

struct FeatureSet {
  FeatureCloud sharp;       // strongest edge points, few per sector (matched to lines)
  FeatureCloud less_sharp;  // superset of sharp: target lines for the next sweep / the map
  FeatureCloud flat;        // flattest planar points, few per sector (matched to planes)
  FeatureCloud less_flat;   // superset of flat, voxel-downsampled: target planes
};

}  // namespace bipednav::odometry
