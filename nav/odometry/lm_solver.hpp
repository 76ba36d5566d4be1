// Levenberg–Marquardt on LOAM's stacked point-to-line / point-to-plane residuals
// (Zhang & Singh 2014, Eq. 13: x <- x - (J^T J + lambda diag(J^T J))^-1 J^T d), with robust
// weights recomputed from the current residuals at every iteration (IRLS) and an optional
// projection of each step onto the well-constrained directions (localizability.hpp).
// Unknown: increment x = [phi (rad); t (m)] with q = Exp(phi) p + t (residuals.hpp).
#pragma once

#include <vector>

#include "nav/odometry/residuals.hpp"
#include "nav/odometry/robust_kernel.hpp"

namespace bipednav::odometry {

struct LmConfig {
  int max_iterations = 5;
  double initial_lambda = 1e-3;   // relative to diag(J^T W J)
  double lambda_increase = 10.0;
  double lambda_decrease = 0.3;
  double min_step = 1e-6;         // stop when |dx| (rad / m) is below this
  RobustKernel kernel = RobustKernel::kCauchy;
  double kernel_scale = 0.05;     // m
};

struct RegistrationProblem {
  std::vector<LineResidual> lines;
  std::vector<PlaneResidual> planes;
  std::size_t size() const { return lines.size() + planes.size(); }
};

struct LmSummary {
  Vector6d x = Vector6d::Zero();
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
};

/// Normal equations at x with robust weights: H = sum w J^T J, g = sum w J^T r; returns the
/// robust cost and the weight sum.
struct NormalEquations {
  Matrix6d H = Matrix6d::Zero();
  Vector6d g = Vector6d::Zero();
  double cost = 0.0;
  double weight_sum = 0.0;
};
NormalEquations BuildNormalEquations(const RegistrationProblem& problem, const Vector6d& x,
                                     const LmConfig& config);

/// Robust cost only (for step acceptance).
double RobustProblemCost(const RegistrationProblem& problem, const Vector6d& x, const LmConfig& config);

/// Minimises the robust cost from x0; each step dx is replaced by projection * dx. `at_x0`: the
/// normal equations at x0 when the caller has built them already (the result is the same).
LmSummary SolveLm(const RegistrationProblem& problem, const Vector6d& x0, const LmConfig& config,
                  const Matrix6d& projection = Matrix6d::Identity(), const NormalEquations* at_x0 = nullptr);

}  // namespace bipednav::odometry
