// The LOAM registration loop of scan-to-map matching:
// alternate (1) finding point-to-line / point-to-plane correspondences at the current estimate
// and (2) Levenberg–Marquardt on them (lm_solver.hpp), re-anchoring the estimate after each
// round as T <- T * Exp(x). Localizability is analysed on every round's normal matrix
// (localizability.hpp) and steps are projected onto the well-constrained directions, so weakly
// constrained directions keep the initial estimate (the prior).
#pragma once

#include <functional>

#include "nav/common/result.hpp"

#include "nav/odometry/localizability.hpp"
#include "nav/odometry/lm_solver.hpp"

namespace bipednav::odometry {

struct RegistrationConfig {
  int max_rounds = 2;                  // correspondence searches (the prior starts close)
  double convergence_rotation = 2e-5;  // rad: stop when a round moves less than this ...
  double convergence_translation = 1e-4;  // ... and less than this (m)
  LmConfig lm;
  LocalizabilityConfig localizability;
};

/// Fills `problem` with residuals for the estimate T (target-from-source). Contract: source
/// points `p` stay in the source frame, target geometry is re-expressed in the frame of T
/// (multiplied by T^-1), so the increment x refines T as T * Exp(x).
using CorrespondenceFn = std::function<void(const Eigen::Isometry3d& estimate, RegistrationProblem* problem)>;

struct RegistrationResult {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  // target-from-source
  Localizability localizability;  // of the last round
  int lines = 0;   // correspondences of the last round
  int planes = 0;
  int rounds = 0;
  double final_cost = 0.0;
};

/// `up_in_target`: gravity's up in the target frame (the map's, z for the odometry frame).
RegistrationResult Register(const CorrespondenceFn& find, const Eigen::Isometry3d& initial, const Eigen::Vector3d& up_in_target,
                            const RegistrationConfig& config);

Result<void> Validate(const RegistrationConfig& config);

}  // namespace bipednav::odometry
