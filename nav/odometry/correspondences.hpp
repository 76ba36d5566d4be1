// Correspondence search for the LOAM registrations (Zhang & Singh 2014, Sec. V-B and VI).
// Scan-to-scan (previous sweep as target, with one KD-tree per ring):
//   edge point i -> line through its nearest previous edge point j (within max_distance) and
//   the nearest previous edge point l on another ring (|ring_l - ring_j| <= max_ring_offset);
//   planar point i -> plane through the nearest previous planar point j, the nearest point l on
//   j's ring and the nearest point m on a nearby ring (l, m within max_support_distance).
// Scan-to-map (map as target, rings meaningless): the `knn` nearest map points are analysed by
//   their covariance: an edge if the largest eigenvalue exceeds `line_eigen_ratio` times the
//   second, a plane if all points lie within `plane_fit_tolerance` of the fitted plane and the
//   patch is not a line (second eigenvalue >= min_plane_spread^2).
// All neighbours must be within `max_distance` of the query. Output residuals follow the
// CorrespondenceFn contract of registration.hpp.
#pragma once

#include "nav/odometry/feature_set.hpp"
#include "nav/odometry/kd_index.hpp"
#include "nav/odometry/lm_solver.hpp"

namespace bipednav::odometry {

struct CorrespondenceConfig {
  double max_distance = 1.0;          // m, nearest neighbours farther than this are not used
  double max_support_distance = 2.0;  // m, scan-to-scan: other-ring points (rings are far apart on the ground)
  int knn = 8;                        // scan-to-map: neighbours fitted (LOAM: 5; 8 is steadier)
  int max_ring_offset = 2;            // scan-to-scan edges: rings of the two line points
  double line_eigen_ratio = 3.0;      // scan-to-map edges (LOAM mapping: 3)
  double plane_fit_tolerance = 0.02;  // m, scan-to-map planes
  double min_plane_spread = 0.02;     // m
};

/// A target cloud with its KD-tree.
struct IndexedCloud {
  FeatureCloud cloud;
  KdIndex index;
  void Build() { index.Build(cloud); }
};

/// A target cloud with one KD-tree over all points and, per ring, its points sorted by
/// azimuth (scan-to-scan targets): the nearest point of a given ring is searched in an azimuth
/// window around the query, like LOAM's search along the sorted scan lines.
struct RingIndexedCloud {
  IndexedCloud all;
  std::vector<std::vector<std::pair<float, int>>> rings;  // ring -> (azimuth rad, index), sorted
  void Build(FeatureCloud cloud, int num_rings);
  /// Nearest point of `ring` (other than `exclude`) within sqrt(max_d2) of q, or -1.
  int NearestInRing(int ring, const Eigen::Vector3f& q, int exclude, float max_d2, float* d2) const;
};

/// LOAM scan-to-scan: source = current sharp / flat, target = previous less sharp / less flat.
void FindScanToScan(const FeatureCloud& sharp, const FeatureCloud& flat, const RingIndexedCloud& prev_edges,
                    const RingIndexedCloud& prev_planes, const Eigen::Isometry3d& estimate,
                    const CorrespondenceConfig& config, RegistrationProblem* problem);

/// LOAM scan-to-map: source = current less sharp / less flat, target = map edges / planes.
void FindScanToMap(const FeatureCloud& edges, const FeatureCloud& planes, const IndexedCloud& map_edges,
                   const IndexedCloud& map_planes, const Eigen::Isometry3d& estimate,
                   const CorrespondenceConfig& config, RegistrationProblem* problem);

}  // namespace bipednav::odometry
