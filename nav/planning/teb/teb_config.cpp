#include "nav/planning/teb/teb_config.hpp"

namespace bipednav::planning {

Result<void> Validate(const TebConfig& c) {
  if (!(c.max_vel_x > 0.0)) return MakeError("max_vel_x must be > 0");
  if (!(c.max_vel_x_backwards >= 0.0)) return MakeError("max_vel_x_backwards must be >= 0");
  if (!(c.max_vel_y >= 0.0)) return MakeError("max_vel_y must be >= 0");
  if (!(c.max_vel_theta > 0.0)) return MakeError("max_vel_theta must be > 0");
  if (!(c.acc_lim_x > 0.0) || !(c.acc_lim_theta > 0.0) || !(c.acc_lim_y > 0.0)) {
    return MakeError("acc_lim_x, acc_lim_y and acc_lim_theta must be > 0");
  }
  if (!(c.footprint_radius >= 0.0)) return MakeError("footprint_radius must be >= 0");
  if (!(c.xy_goal_tolerance > 0.0) || !(c.yaw_goal_tolerance > 0.0)) {
    return MakeError("xy_goal_tolerance and yaw_goal_tolerance must be > 0");
  }
  if (!(c.dt_ref > 0.0)) return MakeError("dt_ref must be > 0");
  if (!(c.dt_hysteresis >= 0.0) || !(c.dt_hysteresis < c.dt_ref)) {
    return MakeError("dt_hysteresis must be in [0, dt_ref)");
  }
  if (c.min_samples < 2) return MakeError("min_samples must be >= 2");
  if (c.max_samples < c.min_samples) return MakeError("max_samples must be >= min_samples");
  if (!(c.max_global_plan_lookahead_dist > 0.0)) return MakeError("max_global_plan_lookahead_dist must be > 0");
  if (!(c.force_reinit_new_goal_dist > 0.0)) return MakeError("force_reinit_new_goal_dist must be > 0");
  if (c.feasibility_check_no_poses < 0) return MakeError("feasibility_check_no_poses must be >= 0");
  if (!(c.dynamic_feasibility_horizon >= 0.0)) return MakeError("dynamic_feasibility_horizon must be >= 0");
  if (!(c.min_obstacle_dist >= 0.0)) return MakeError("min_obstacle_dist must be >= 0");
  if (!(c.inflation_dist >= 0.0)) return MakeError("inflation_dist must be >= 0");
  if (!(c.obstacle_association_margin >= 0.0)) return MakeError("obstacle_association_margin must be >= 0");
  if (c.max_obstacles_per_pose < 1) return MakeError("max_obstacles_per_pose must be >= 1");
  if (c.no_inner_iterations < 1 || c.no_outer_iterations < 1) {
    return MakeError("no_inner_iterations and no_outer_iterations must be >= 1");
  }
  if (!(c.penalty_epsilon >= 0.0)) return MakeError("penalty_epsilon must be >= 0");
  if (!(2.0 * c.penalty_epsilon < c.max_vel_theta) || !(2.0 * c.penalty_epsilon < c.acc_lim_x) ||
      !(2.0 * c.penalty_epsilon < c.acc_lim_theta)) {
    return MakeError("penalty_epsilon is too large for the velocity/acceleration limits");
  }
  if (!(c.sigmoid_gain > 0.0)) return MakeError("sigmoid_gain must be > 0");
  if (!(c.dt_min > 0.0) || !(c.dt_min < c.dt_ref)) return MakeError("dt_min must be in (0, dt_ref)");
  if (!(c.ftol_rel >= 0.0)) return MakeError("ftol_rel must be >= 0");
  if (c.lbfgs_storage < 1) return MakeError("lbfgs_storage must be >= 1");
  const double w[] = {c.weight_max_vel_x, c.weight_max_vel_y, c.weight_max_vel_theta,
                      c.weight_acc_lim_x, c.weight_acc_lim_y, c.weight_acc_lim_theta,
                      c.weight_kinematics_nh, c.weight_kinematics_forward_drive,
                      c.weight_optimaltime, c.weight_obstacle, c.weight_inflation,
                      c.weight_dynamic_obstacle, c.weight_dynamic_obstacle_inflation,
                      c.weight_viapoint};
  for (double x : w) {
    if (!(x >= 0.0)) return MakeError("weights must be >= 0");
  }
  if (c.max_number_classes < 1) return MakeError("max_number_classes must be >= 1");
  if (!(c.selection_cost_hysteresis > 0.0)) return MakeError("selection_cost_hysteresis must be > 0");
  if (!(c.homotopy_obstacle_dist >= 0.0)) return MakeError("homotopy_obstacle_dist must be >= 0");
  if (!(c.obstacle_cluster_dist >= 0.0)) return MakeError("obstacle_cluster_dist must be >= 0");
  return {};
}

}  // namespace bipednav::planning
