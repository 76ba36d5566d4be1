// The LOAM registration loop shared by scan-to-scan odometry and scan-to-map refinement:
// alternate (1) finding point-to-line / point-to-plane correspondences at the current estimate
// and (2) Levenberg–Marquardt on them (lm_solver.hpp), re-anchoring the estimate after each
// round as T <- T * Exp(x). Degeneracy is analysed on every round's Hessian (degeneracy.hpp) and
// steps are projected onto the observable directions.
#pragma once

#include <functional>

#include "nav/common/result.hpp"

#include "nav/odometry/degeneracy.hpp"
#include "nav/odometry/lm_solver.hpp"

namespace bipednav::odometry {

struct RegistrationConfig {
  int max_rounds = 3;                  // correspondence searches
  double convergence_rotation = 2e-5;  // rad: stop when a round moves less than this ...
  double convergence_translation = 1e-4;  // ... and less than this (m)
  LmConfig lm;
  DegeneracyConfig degeneracy;
};

/// Fills `problem` with residuals for the estimate T (target-from-source). Contract: source
/// points `p` stay in the source frame, target geometry is re-expressed in the frame of T
/// (multiplied by T^-1), so the increment x refines T as T * Exp(x).
using CorrespondenceFn = std::function<void(const Eigen::Isometry3d& estimate, RegistrationProblem* problem)>;

struct RegistrationResult {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  // target-from-source
  Degeneracy degeneracy;
  int lines = 0;   // correspondences of the last round
  int planes = 0;
  int rounds = 0;
  double final_cost = 0.0;
};

RegistrationResult Register(const CorrespondenceFn& find, const Eigen::Isometry3d& initial,
                            const RegistrationConfig& config);

Result<RegistrationConfig> ValidateRegistrationConfig(const RegistrationConfig& config, const char* who);

}  // namespace bipednav::odometry
