// Velocity limits of Rösmann et al.: per segment, with the velocities of segment_kinematics.hpp,
//   e_v = φ(v ∈ [−max_vel_x_backwards, max_vel_x], ε),  e_ω = φ(ω ∈ [−max_vel_theta, max_vel_theta], ε),
//   and (omnidirectional) e_vy = φ(vy ∈ [−max_vel_y, max_vel_y], ε);
// (drive mode and γ gain come from the shared BandKinematics) cost Σ weight_max_vel_x e_v² + weight_max_vel_y e_vy² + weight_max_vel_theta e_ω².
#pragma once

#include <Eigen/Core>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"
#include "nav/planning/teb/teb_config.hpp"

namespace bipednav::planning {

struct VelocityTerm {
  double weight_x = 10.0;      // weight_max_vel_x
  double weight_y = 10.0;      // weight_max_vel_y (omnidirectional only)
  double weight_theta = 10.0;  // weight_max_vel_theta
  double max_vel_x = 0.5, max_vel_x_backwards = 0.2, max_vel_y = 0.2, max_vel_theta = 0.5;
  double epsilon = 0.05;

  static VelocityTerm FromConfig(const TebConfig& c);
  double Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const;
};

}  // namespace bipednav::planning
