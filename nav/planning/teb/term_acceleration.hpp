// Acceleration limits of Rösmann et al.: for consecutive segments k, k+1 with velocities from
// segment_kinematics.hpp, a_k = 2 (v_{k+1} − v_k) / (ΔT_k + ΔT_{k+1}); at the start
// a = (v_0 − v_start) / ΔT_0 with the robot's measured velocity, and (unless free_goal_vel) at
// the goal a = (v_goal − v_{n−2}) / ΔT_{n−2} with v_goal = 0. Each component (x, y in omni mode,
// θ) is penalised by φ(a ∈ [−acc_lim, acc_lim], ε); cost Σ weight_acc_lim_* e².
#pragma once

#include <Eigen/Core>

#include "nav/common/pose2d.hpp"
#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"
#include "nav/planning/teb/teb_config.hpp"

namespace bipednav::planning {

struct AccelerationTerm {
  double weight_x = 5.0;      // weight_acc_lim_x
  double weight_y = 5.0;      // weight_acc_lim_y (omnidirectional only)
  double weight_theta = 5.0;  // weight_acc_lim_theta
  double acc_lim_x = 0.3, acc_lim_y = 0.2, acc_lim_theta = 0.5;
  double epsilon = 0.05;
  Twist2D start_velocity;          // body frame, the robot's current velocity
  bool constrain_goal = true;      // false: free goal velocity
  Twist2D goal_velocity;           // body frame, usually zero

  static AccelerationTerm FromConfig(const TebConfig& c, const Twist2D& start_velocity,
                                     bool constrain_goal);
  double Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const;
};

}  // namespace bipednav::planning
