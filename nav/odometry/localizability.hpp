// Degeneracy-aware registration: which planar directions a LOAM registration constrains.
// After Zhang, Kaess & Singh, "On degeneracy of optimization-based state estimation problems"
// (ICRA 2016): the eigenvectors of the registration's normal matrix whose eigenvalues are small
// are unobservable; LM steps are projected off them ("solution remapping"), so the estimate keeps
// its prior (proprioception) there. Here the analysis is done on the directions a walking robot
// navigates in:
//   1. Normal matrix H = sum_i w_i J_i^T J_i over the final correspondences (robust weights w_i),
//      increment x = [phi; t] in the source (LiDAR) frame, as lm_solver.hpp. (Floor patches
//      arrive levelled, correspondences.hpp: their noisy tilt must not "constrain" x, y or yaw;
//      cf. the per-direction contribution filtering of X-ICP, Tuna et al. 2023.)
//   2. Gravity-aligned coordinates y = [t.h1, t.h2, L phi.up | L phi.h1, L phi.h2, t.up]
//      (h1: the LiDAR x axis levelled, h2 = up x h1, L: rotation length scale, so all of y is in
//      metres); H_y = B^T H B with x = B y.
//   3. Planar information = Schur complement of the nuisance block (z, roll, pitch):
//      Lambda = H_pp - H_pn H_nn^-1 H_np (3x3, units: residuals per m^2). Its eigen-directions
//      with eigenvalue < min_information are weak ("degenerate"): fewer than about that many
//      correspondences pin the robot along them. Floor only: x, y, yaw; one wall: the direction
//      along it; a corridor: its axis; a single pillar: orbiting it; a box room: none.
//   4. Vertical analysis: eigenvalues of H_nn below min_information (no floor in view).
//   5. Aligned information (after X-ICP's per-direction localizability, Tuna et al. 2023): for
//      each eigen-direction v, only residual rows j whose planar part is aligned with it
//      (|j.v| >= alignment_cos |j|) count; a direction is weak when either its eigenvalue or its
//      aligned information is below min_information. Along a wall every wall row is nearly
//      orthogonal to v: the small components that the noise of fitted normals adds would
//      otherwise sum, over thousands of rows, to a spurious constraint.
// Frames: source (LiDAR) frame for x; the planar coordinates are levelled LiDAR axes.
#pragma once

#include <string>

#include "nav/odometry/lm_solver.hpp"
#include "nav/odometry/so3.hpp"

namespace bipednav::odometry {

struct LocalizabilityConfig {
  double rotation_length_scale = 2.0;  // L, m: a rotation of 1/L rad weighs as 1 m
  double min_information = 12.0;       // eigenvalue of Lambda (unit-weight residuals per m^2)
  double alignment_cos = 0.3;          // rows counted in a direction's aligned information
  int min_correspondences = 30;        // fewer: nothing is observable ("few features")
};

struct Localizability {
  bool degenerate = false;           // some planar direction (x, y, yaw) is weak
  bool vertical_degenerate = false;  // some of z, roll, pitch is weak
  int weak_directions = 0;           // planar ones, 0..3
  std::string reason;                // empty when well conditioned, e.g. "x, y, yaw" or "along 90 deg"
  // Eigen-pairs of Lambda, weak directions first (each group by ascending eigenvalue); columns of
  // eigenvectors in y_p = [t.h1, t.h2, L phi.up].
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
  Eigen::Matrix3d eigenvectors = Eigen::Matrix3d::Identity();
  Eigen::Vector3d aligned_information = Eigen::Vector3d::Zero();  // per eigen-direction
  Eigen::Matrix3d planar_information = Eigen::Matrix3d::Zero();  // Lambda with weak directions removed
  Matrix6d projection = Matrix6d::Identity();  // LM step projection onto the strong directions (x coords)
  Eigen::Vector3d h1 = Eigen::Vector3d::UnitX(), h2 = Eigen::Vector3d::UnitY(), up = Eigen::Vector3d::UnitZ();  // source frame
};

/// Analyses `problem` linearised at increment x, given its robust normal matrix there
/// (H = BuildNormalEquations(problem, x, lm).H, which the LM solve's first step shares); `up` is
/// gravity's up in the source frame.
Localizability AnalyseLocalizability(const RegistrationProblem& problem, const Vector6d& x, const Matrix6d& H,
                                     const Eigen::Vector3d& up, const LmConfig& lm, const LocalizabilityConfig& config);

/// The result for a registration with too few correspondences: nothing observable.
Localizability FewFeatures(int found, const LocalizabilityConfig& config);

/// Names weak planar directions for logs: "x, y, yaw", "yaw", "along 90 deg" (the angle of the
/// direction in the frame whose x axis is at `heading` rad from h1, e.g. the world).
std::string DescribeWeakDirections(const Localizability& l, double heading);

}  // namespace bipednav::odometry
