#include "nav/odometry/registration.hpp"

#include <string>

namespace bipednav::odometry {

RegistrationResult Register(const CorrespondenceFn& find, const Eigen::Isometry3d& initial,
                            const RegistrationConfig& config) {
  RegistrationResult out;
  out.transform = initial;
  RegistrationProblem problem;
  for (int round = 0; round < config.max_rounds; ++round) {
    problem.lines.clear();
    problem.planes.clear();
    find(out.transform, &problem);
    out.rounds = round + 1;
    out.lines = static_cast<int>(problem.lines.size());
    out.planes = static_cast<int>(problem.planes.size());
    const int n = out.lines + out.planes;
    if (n < config.degeneracy.min_correspondences) {
      out.degeneracy = FewFeatures(n, config.degeneracy);
      return out;
    }
    const NormalEquations ne = BuildNormalEquations(problem, Vector6d::Zero(), config.lm);
    out.degeneracy = AnalyseDegeneracy(ne.H / std::max(ne.weight_sum, 1e-12), config.degeneracy);
    const LmSummary lm = SolveLm(problem, Vector6d::Zero(), config.lm, out.degeneracy.projection);
    out.final_cost = lm.final_cost;
    out.transform = out.transform * IncrementToIsometry(lm.x);
    if (lm.x.head<3>().norm() < config.convergence_rotation &&
        lm.x.tail<3>().norm() < config.convergence_translation)
      break;
  }
  return out;
}

Result<RegistrationConfig> ValidateRegistrationConfig(const RegistrationConfig& c, const char* who) {
  const std::string w(who);
  if (c.max_rounds < 1) return MakeError(w + ": max_rounds must be >= 1");
  if (c.lm.max_iterations < 1) return MakeError(w + ": lm.max_iterations must be >= 1");
  if (!(c.lm.kernel_scale > 0.0)) return MakeError(w + ": lm.kernel_scale must be > 0");
  if (!(c.lm.initial_lambda >= 0.0) || !(c.lm.lambda_increase > 1.0) ||
      !(c.lm.lambda_decrease > 0.0 && c.lm.lambda_decrease < 1.0))
    return MakeError(w + ": need lambda >= 0, lambda_increase > 1, 0 < lambda_decrease < 1");
  if (!(c.degeneracy.rotation_length_scale > 0.0) || !(c.degeneracy.min_eigenvalue >= 0.0) ||
      !(c.degeneracy.planar_share > 0.0 && c.degeneracy.planar_share <= 1.0) ||
      c.degeneracy.min_correspondences < 6)
    return MakeError(w + ": bad degeneracy parameters (min_correspondences >= 6)");
  return c;
}

}  // namespace bipednav::odometry
