#include "nav/odometry/lm_solver.hpp"

#include <Eigen/Cholesky>

namespace bipednav::odometry {

NormalEquations BuildNormalEquations(const RegistrationProblem& problem, const Vector6d& x,
                                     const LmConfig& config) {
  const IncrementLinearization lin(x);
  NormalEquations ne;
  Jacobian3x6 J3;
  Jacobian1x6 J1;
  for (const LineResidual& l : problem.lines) {
    const Eigen::Vector3d r = EvaluateLine(l, lin, &J3);
    const double s = r.norm();
    const double w = RobustWeight(config.kernel, s, config.kernel_scale);
    ne.H.noalias() += w * J3.transpose() * J3;
    ne.g.noalias() += w * J3.transpose() * r;
    ne.cost += RobustCost(config.kernel, s, config.kernel_scale);
    ne.weight_sum += w;
  }
  for (const PlaneResidual& p : problem.planes) {
    const double r = EvaluatePlane(p, lin, &J1);
    const double s = std::abs(r);
    const double w = RobustWeight(config.kernel, s, config.kernel_scale);
    ne.H.noalias() += w * J1.transpose() * J1;
    ne.g.noalias() += (w * r) * J1.transpose();
    ne.cost += RobustCost(config.kernel, s, config.kernel_scale);
    ne.weight_sum += w;
  }
  return ne;
}

double RobustProblemCost(const RegistrationProblem& problem, const Vector6d& x, const LmConfig& config) {
  const IncrementLinearization lin(x);
  double cost = 0.0;
  for (const LineResidual& l : problem.lines)
    cost += RobustCost(config.kernel, EvaluateLine(l, lin, nullptr).norm(), config.kernel_scale);
  for (const PlaneResidual& p : problem.planes)
    cost += RobustCost(config.kernel, std::abs(EvaluatePlane(p, lin, nullptr)), config.kernel_scale);
  return cost;
}

LmSummary SolveLm(const RegistrationProblem& problem, const Vector6d& x0, const LmConfig& config,
                  const Matrix6d& projection, const NormalEquations* at_x0) {
  LmSummary out;
  out.x = x0;
  if (problem.size() == 0) return out;
  double lambda = config.initial_lambda;
  NormalEquations ne = at_x0 ? *at_x0 : BuildNormalEquations(problem, out.x, config);
  out.initial_cost = ne.cost;
  double cost = ne.cost;
  for (int it = 0; it < config.max_iterations; ++it) {
    out.iterations = it + 1;
    Matrix6d A = ne.H;
    A.diagonal() += lambda * ne.H.diagonal().cwiseMax(1e-9);
    const Vector6d dx = projection * Eigen::LDLT<Matrix6d>(A).solve(-ne.g);
    if (!dx.allFinite()) break;
    const Vector6d x_new = out.x + dx;
    const double new_cost = RobustProblemCost(problem, x_new, config);
    if (new_cost < cost) {
      out.x = x_new;
      cost = new_cost;
      lambda *= config.lambda_decrease;
      if (dx.norm() < config.min_step || it + 1 == config.max_iterations) break;  // (no step uses ne again)
      ne = BuildNormalEquations(problem, out.x, config);
    } else {
      lambda *= config.lambda_increase;
      if (dx.norm() < config.min_step) break;
    }
  }
  out.final_cost = cost;
  return out;
}

}  // namespace bipednav::odometry
