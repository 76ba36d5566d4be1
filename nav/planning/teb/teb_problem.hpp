// The penalised least-squares problem of Rösmann et al.: f(b) = Σ_terms weight · Σ e², built
// from the list of cost terms (one per header), skipping weight-0 terms and terms with nothing
// attached — like teb_local_planner's AddEdges*, without ROS inside the math.
#pragma once

#include <Eigen/Core>
#include <variant>
#include <vector>

#include "nav/common/pose2d.hpp"
#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/obstacle.hpp"
#include "nav/planning/teb/teb_config.hpp"
#include "nav/planning/teb/term_acceleration.hpp"
#include "nav/planning/teb/term_dynamic_obstacle.hpp"
#include "nav/planning/teb/term_forward_drive.hpp"
#include "nav/planning/teb/term_kinematics_nh.hpp"
#include "nav/planning/teb/term_obstacle.hpp"
#include "nav/planning/teb/term_time_optimal.hpp"
#include "nav/planning/teb/term_velocity.hpp"
#include "nav/planning/teb/term_via_point.hpp"

namespace bipednav::planning {

using CostTerm = std::variant<TimeOptimalTerm, KinematicsNhTerm, ForwardDriveTerm, VelocityTerm,
                              AccelerationTerm, ObstacleTerm, DynamicObstacleTerm, ViaPointTerm>;

/// What the problem needs besides the band (all world frame).
struct ProblemInputs {
  Twist2D start_velocity;                   // body frame, measured robot velocity
  bool goal_is_final = true;                // the band's end is the final goal (rest there)
  const ObstacleList* obstacles = nullptr;  // static and moving
  const std::vector<Eigen::Vector2d>* via_points = nullptr;
};

/// The problem: its terms plus the shared per-evaluation kinematics cache.
struct TebProblem {
  std::vector<CostTerm> terms;
  mutable BandKinematics kinematics;  // scratch, recomputed by every Evaluate*

  /// f(b); when grad is not null it is resized to b.size(), zeroed and filled with ∇f.
  double Evaluate(const Band& band, Eigen::VectorXd* grad) const;
  /// Cost of one term alone (gradient likewise resized, zeroed and filled).
  double EvaluateTerm(const CostTerm& term, const Band& band, Eigen::VectorXd* grad) const;
};

/// Builds the terms for the band's current shape (obstacle and via-point attachment depend on it).
TebProblem BuildProblem(const Band& band, const ProblemInputs& in, const TebConfig& c);

}  // namespace bipednav::planning
