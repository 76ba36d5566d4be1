// Ground labelling for the LOAM feature extractor (after LeGO-LOAM, Shan & Englot 2018): a return
// of a downward ring and the return of the ring above it at the same azimuth are ground when the
// segment between them is within `max_slope` of horizontal. Ground points are never edge
// candidates: on the floor the curvature of Eq. (1) is range noise only, and the "edges" it
// produced lie on the rings, circles around the sensor that travel with it, so their map lines
// dragged the estimate back (an open forest, where the floor is most of the view: final drift
// ~3.2 % -> ~1.9 %). They stay planar candidates (z, roll and pitch).
// Frame: the sweep's sensor frame; `up` is the gravity-up direction in it (from the base frame,
// Digit's pelvis being upright within a few degrees).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "nav/common/parallel_for.hpp"
#include "nav/common/sensor_data.hpp"

namespace bipednav::odometry {

struct GroundLabelConfig {
  bool enabled = true;
  double max_slope = 0.175;      // rad (10 deg, LeGO-LOAM)
  double azimuth_bin = 0.00698;  // rad (0.4 deg), the pairing tolerance between rings
};

/// by_ring[r] = the returns of ring r (0 = lowest) in firing order; returns ground[r][k] for
/// by_ring[r][k]. Only returns below the sensor (p . up < 0) are considered. With a pool the
/// returns' azimuth bins are computed ring by ring on it (same result).
std::vector<std::vector<char>> LabelGround(const std::vector<std::vector<const LidarPoint*>>& by_ring,
                                           const Eigen::Vector3f& up, const GroundLabelConfig& config,
                                           ParallelFor* pool = nullptr);

}  // namespace bipednav::odometry
