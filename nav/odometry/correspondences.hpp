// Correspondence search for LOAM's scan-to-map registration (Zhang & Singh 2014, Sec. VI):
// the `knn` nearest map points of each source feature are analysed by
//   their covariance: an edge if the largest eigenvalue exceeds `line_eigen_ratio` times the
//   second, a plane if all points lie within `plane_fit_tolerance` of the fitted plane and the
//   patch is not a line (second eigenvalue >= min_plane_spread^2 and >= min_plane_aspect times the
//   largest: the points of a far floor ring are nearly collinear, and a "plane" through them turns
//   freely about the ring, constraining directions it cannot know). A plane whose normal is within
//   level_patch_angle_deg of the target frame's z (gravity up: the map is kept in the odometry
//   frame) is levelled through its mean: on a floor the fitted tilt is range noise, and tilted
//   floor patches would constrain (and pull) the horizontal position and heading.
// All neighbours must be within `max_distance` of the query. Output residuals follow the
// CorrespondenceFn contract of registration.hpp.
#pragma once

#include "nav/common/parallel_for.hpp"
#include "nav/odometry/feature_set.hpp"
#include "nav/odometry/neighbour_grid.hpp"
#include "nav/odometry/lm_solver.hpp"

namespace bipednav::odometry {

struct CorrespondenceConfig {
  double max_distance = 1.0;          // m, nearest neighbours farther than this are not used
  int knn = 8;                        // neighbours fitted (LOAM: 5; 8 is steadier)
  double line_eigen_ratio = 3.0;      // edges (LOAM mapping: 3)
  double plane_fit_tolerance = 0.05;  // m, planes (3 sigma of the VLP-16's 1.5 cm range noise)
  double min_plane_spread = 0.02;     // m
  double min_plane_aspect = 0.01;     // second / largest covariance eigenvalue of a patch
  double level_patch_angle_deg = 20.0;  // floor-like patches are levelled (0 disables)
  bool use_edges = false;             // point-to-line correspondences for edge features (see below)
};

/// A target cloud with its neighbour grid (cells of `cell` m; any size gives the same answers).
struct IndexedCloud {
  FeatureCloud cloud;
  NeighbourGrid index;
  void Build(double cell = 1.0) { index.Build(cloud, cell); }
};

/// LOAM scan-to-map: source = current less sharp / less flat, target = map edges / planes.
/// With a pool the source points are matched on its threads; the residuals are the same and in
/// the same order (each point's search is independent; the results are gathered in point order).
void FindScanToMap(const FeatureCloud& edges, const FeatureCloud& planes, const IndexedCloud& map_edges,
                   const IndexedCloud& map_planes, const Eigen::Isometry3d& estimate,
                   const CorrespondenceConfig& config, RegistrationProblem* problem, ParallelFor* pool = nullptr);

}  // namespace bipednav::odometry
