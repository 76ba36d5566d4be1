// Degeneracy detection for the LOAM registration (Zhang, Kaess & Singh, "On degeneracy of
// optimization-based state estimation problems", ICRA 2016). The Gauss–Newton Hessian
// H = J^T W J of a registration, normalised by the total weight and with the rotation block
// scaled by a length L (H' = S H S, S = diag(1/L, 1/L, 1/L, 1, 1, 1)), is eigen-decomposed; an
// eigen-direction with eigenvalue below `min_eigenvalue` is unobservable: it is not updated
// ("solution remapping"), so it keeps the motion prediction instead of drifting on noise.
// Axes: x = [roll, pitch, yaw rotation vector (rad); x, y, z translation (m)] in the sensor frame.
// A weak direction is "planar" when more than `planar_share` of its (unit) eigenvector lies on
// yaw, x and y: those matter to the 2-D navigator and set `degenerate`; weak directions in
// z/roll/pitch only (e.g. no ground in view) set `vertical_degenerate`.
// Limit: range noise tilts fitted plane normals (by ~noise / point spacing) and so adds spurious
// horizontal information. Scan-to-map planes (8-NN fits) are barely affected (a ground-only
// sweep with 1 cm noise: planar eigenvalues ~1e-4); scan-to-scan planes (3 points) reach
// ~0.005-0.02, close to the default threshold, so the mapping step's flag is the reliable one.
#pragma once

#include <string>

#include "nav/odometry/so3.hpp"

namespace bipednav::odometry {

struct DegeneracyConfig {
  double rotation_length_scale = 2.0;  // L, m
  double min_eigenvalue = 0.015;       // of H' (dimensionless per unit of weight)
  double planar_share = 0.5;           // of a weak eigenvector's squared norm on yaw, x, y
  int min_correspondences = 30;        // fewer: "few features", the registration is skipped
};

struct Degeneracy {
  bool degenerate = false;           // planar DoF (x, y, yaw) unobservable or too few features
  bool vertical_degenerate = false;  // only z / roll / pitch unobservable
  std::string reason;                // empty when well conditioned
  Vector6d eigenvalues = Vector6d::Zero();  // of H', ascending
  int weak_directions = 0;
  /// Projection (in x coordinates) of an update onto the observable directions.
  Matrix6d projection = Matrix6d::Identity();
};

/// Analyses a normalised Hessian (H / sum of weights) of a registration.
Degeneracy AnalyseDegeneracy(const Matrix6d& normalised_hessian, const DegeneracyConfig& config);

/// The result for a registration with too few correspondences.
Degeneracy FewFeatures(int found, const DegeneracyConfig& config);

}  // namespace bipednav::odometry
