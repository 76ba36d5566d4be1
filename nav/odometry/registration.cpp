#include "nav/odometry/registration.hpp"

#include <string>

namespace bipednav::odometry {

RegistrationResult Register(const CorrespondenceFn& find, const Eigen::Isometry3d& initial, const Eigen::Vector3d& up_in_target,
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
    if (n < config.localizability.min_correspondences) {
      out.localizability = FewFeatures(n, config.localizability);
      return out;
    }
    const Eigen::Vector3d up = out.transform.linear().transpose() * up_in_target;  // in the source frame
    const NormalEquations at_zero = BuildNormalEquations(problem, Vector6d::Zero(), config.lm);  // (analysis and first step)
    out.localizability = AnalyseLocalizability(problem, Vector6d::Zero(), at_zero.H, up, config.lm, config.localizability);
    const LmSummary lm = SolveLm(problem, Vector6d::Zero(), config.lm, out.localizability.projection, &at_zero);
    out.final_cost = lm.final_cost;
    out.transform = out.transform * IncrementToIsometry(lm.x);
    if (lm.x.head<3>().norm() < config.convergence_rotation && lm.x.tail<3>().norm() < config.convergence_translation)
      break;
  }
  return out;
}

Result<void> Validate(const RegistrationConfig& c) {
  if (c.max_rounds < 1) return MakeError("max_rounds must be >= 1");
  if (c.lm.max_iterations < 1) return MakeError("lm.max_iterations must be >= 1");
  if (!(c.lm.kernel_scale > 0.0)) return MakeError("lm.kernel_scale must be > 0");
  if (!(c.lm.initial_lambda >= 0.0) || !(c.lm.lambda_increase > 1.0) ||
      !(c.lm.lambda_decrease > 0.0 && c.lm.lambda_decrease < 1.0))
    return MakeError("need lambda >= 0, lambda_increase > 1, 0 < lambda_decrease < 1");
  const LocalizabilityConfig& l = c.localizability;
  if (!(l.rotation_length_scale > 0.0) || !(l.min_information >= 0.0) ||
      l.min_correspondences < 6)
    return MakeError("bad localizability parameters (need L > 0, min_information >= 0, min_correspondences >= 6)");
  return {};
}

}  // namespace bipednav::odometry
