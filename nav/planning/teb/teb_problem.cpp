#include "nav/planning/teb/teb_problem.hpp"

#include <algorithm>

namespace bipednav::planning {

TebProblem BuildProblem(const Band& band, const ProblemInputs& in, const TebConfig& c) {
  TebProblem problem;
  problem.kinematics.mode = DriveModeOf(c);
  problem.kinematics.sigmoid_gain = c.sigmoid_gain;
  std::vector<CostTerm>& terms = problem.terms;
  if (c.weight_optimaltime > 0.0) terms.push_back(TimeOptimalTerm{c.weight_optimaltime});
  // As in teb_local_planner, the arc term also applies to an omnidirectional robot, whose
  // weight_kinematics_nh is then small (it prefers walking forwards but may sidestep).
  if (c.weight_kinematics_nh > 0.0) terms.push_back(KinematicsNhTerm{c.weight_kinematics_nh});
  if (DriveModeOf(c) == DriveMode::kDifferential && c.weight_kinematics_forward_drive > 0.0) {
    terms.push_back(ForwardDriveTerm{c.weight_kinematics_forward_drive});
  }
  const VelocityTerm vel = VelocityTerm::FromConfig(c);
  if (vel.weight_x > 0.0 || vel.weight_theta > 0.0 ||
      (DriveModeOf(c) == DriveMode::kOmnidirectional && vel.weight_y > 0.0)) {
    terms.push_back(vel);
  }
  const AccelerationTerm acc = AccelerationTerm::FromConfig(c, in.start_velocity,
                                                            in.goal_is_final && !c.free_goal_vel);
  if (acc.weight_x > 0.0 || acc.weight_theta > 0.0 ||
      (DriveModeOf(c) == DriveMode::kOmnidirectional && acc.weight_y > 0.0)) {
    terms.push_back(acc);
  }
  if (in.obstacles && !in.obstacles->empty()) {
    const double reach = std::max(c.min_obstacle_dist + c.penalty_epsilon, c.inflation_dist) +
                         c.obstacle_association_margin;
    const double weight_inflation = c.inflation_dist > 0.0 ? c.weight_inflation : 0.0;
    if (c.weight_obstacle > 0.0 || weight_inflation > 0.0) {
      std::vector<SegmentObstaclePair> pairs = AttachObstacles(band, *in.obstacles, reach, c.max_obstacles_per_pose);
      if (!pairs.empty()) {
        terms.push_back(ObstacleTerm{c.weight_obstacle, c.min_obstacle_dist, c.penalty_epsilon, weight_inflation,
                                     c.inflation_dist, std::move(pairs)});
      }
    }
    DynamicObstacleTerm dyn{c.weight_dynamic_obstacle, c.weight_dynamic_obstacle_inflation,
                            c.min_obstacle_dist, c.inflation_dist, c.penalty_epsilon, {}};
    for (const TebObstacle& o : *in.obstacles) {
      if (o.IsDynamic()) dyn.obstacles.push_back(o);
    }
    if (!dyn.obstacles.empty() && (dyn.weight > 0.0 || dyn.weight_inflation > 0.0)) {
      terms.push_back(std::move(dyn));
    }
  }
  if (in.via_points && !in.via_points->empty() && c.weight_viapoint > 0.0) {
    std::vector<ViaPointPair> pairs = AttachViaPoints(band, *in.via_points);
    if (!pairs.empty()) terms.push_back(ViaPointTerm{c.weight_viapoint, std::move(pairs)});
  }
  return problem;
}

double TebProblem::EvaluateTerm(const CostTerm& term, const Band& band, Eigen::VectorXd* grad) const {
  if (grad) grad->setZero(band.b.size());
  kinematics.Compute(band);
  return std::visit([&](const auto& t) { return t.Evaluate(band, kinematics, grad); }, term);
}

double TebProblem::Evaluate(const Band& band, Eigen::VectorXd* grad) const {
  if (grad) grad->setZero(band.b.size());
  kinematics.Compute(band);
  double f = 0.0;
  for (const CostTerm& t : terms) {
    f += std::visit([&](const auto& term) { return term.Evaluate(band, kinematics, grad); }, t);
  }
  return f;
}

}  // namespace bipednav::planning
