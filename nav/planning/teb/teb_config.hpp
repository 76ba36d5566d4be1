// Configuration of the Timed-Elastic-Band local planner (Rösmann et al.; docs/architecture.md).
// Parameter names and meanings follow ROS teb_local_planner so configs carry over. Units: m, s,
// rad; velocities in the robot body frame (x forward, y left). Defaults are chosen for Digit:
//  - Digit walks about 0.5–1 m/s in navigation use and the paper's sim-1 run covers ~6 m in ~30 s
//    of motion, so a conservative max_vel_x = 0.5 m/s; walking backwards is slow and blind-ish
//    (rear camera only): 0.2 m/s. Digit turns in place at up to ~1 rad/s (the stand-in
//    walker's and the Digit link's yaw-rate limit): max_vel_theta = 1 rad/s. Until session 11
//    it was 0.5 rad/s; among people that was too slow to get out of the way (a robot turning
//    0.9 rad to a waiting spot took ~3 s while a walker came up behind it; docs/pedestrians.md,
//    item 10).
//  - A walking biped changes speed over several steps (~0.4 s each): acc_lim_x = 0.3 m/s²;
//    its turn rate changes faster (the walker allows 1.5 rad/s²): acc_lim_theta = 1 rad/s².
//  - Digit's footprint circle (arms tucked, feet) is ~0.3 m radius; min_obstacle_dist = 0.35 m
//    from the robot centre keeps ~5 cm of margin beyond the footprint; inflation_dist = 0.6 m
//    makes the band prefer a wider berth without forbidding narrow passages.
//  - The local costmap is 4 m × 4 m centred on the robot, so the band looks 2 m ahead.
#pragma once

#include "nav/common/result.hpp"

namespace bipednav::planning {

enum class DriveMode {
  kDifferential,     // the paper's model of Digit: vx and wz only, non-holonomic arc constraint
  kOmnidirectional,  // lateral stepping allowed: vx, vy, wz with their own limits
};

struct TebConfig {
  // --- Robot limits (body frame) ---
  double max_vel_x = 0.5;            // m/s forward
  double max_vel_x_backwards = 0.2;  // m/s backwards (positive number)
  // m/s lateral. As in teb_local_planner, > 0 makes the band omnidirectional (DriveModeOf); 0 is
  // the paper's differential walker.
  double max_vel_y = 0.0;
  double max_vel_theta = 1.0;        // rad/s
  double acc_lim_x = 0.3;            // m/s²
  double acc_lim_y = 0.2;            // m/s², omnidirectional mode only
  double acc_lim_theta = 1.0;        // rad/s²
  double footprint_radius = 0.3;     // m, circle used for collision (feasibility) checks

  // --- Goal ---
  // TEB's own goal check stays inside the executive's, which judges arrival with the scenario's
  // tolerances (the paper's success criterion is 0.2 m / 0.2 rad; teb_local_planner's 0.2 / 0.2).
  double xy_goal_tolerance = 0.05;   // m
  double yaw_goal_tolerance = 0.05;  // rad
  bool free_goal_vel = false;        // false: the band must come to rest at the final goal

  // --- Trajectory (band) ---
  double dt_ref = 0.3;               // s, desired ΔT between consecutive poses
  double dt_hysteresis = 0.1;        // s, resize when ΔT leaves [dt_ref - h, dt_ref + h]
  int min_samples = 3;               // poses, lower bound when shrinking
  int max_samples = 60;              // poses, upper bound when growing
  double max_global_plan_lookahead_dist = 2.0;  // m along the global path (half the local map)
  double global_plan_viapoint_sep = -1.0;       // m between via-points on the path; <= 0: none
  double force_reinit_new_goal_dist = 0.5;      // m, local-goal jump that discards the warm start
  int feasibility_check_no_poses = 5;           // first poses checked against the local costmap
  double dynamic_feasibility_horizon = 0.0;     // s of band time moving obstacles are checked for

  // --- Obstacles (distances from the robot centre to the obstacle surface) ---
  double min_obstacle_dist = 0.35;   // m, ρ_min of the paper
  double inflation_dist = 0.6;       // m, soft buffer (penalised, not forbidden)
  double obstacle_association_margin = 0.3;  // m beyond inflation_dist to attach obstacles to segments
  int max_obstacles_per_pose = 8;            // nearest obstacles attached to each band segment

  // --- Optimisation (penalised least squares solved with NLopt LD_LBFGS) ---
  // no_inner_iterations is the NLopt evaluation budget per outer iteration (teb_local_planner
  // counts Levenberg–Marquardt iterations; a quasi-Newton step needs more, cheaper evaluations).
  int no_inner_iterations = 60;
  int no_outer_iterations = 2;       // the band is resized between outer iterations
  // Budget of the alternatives that are not the currently selected band (homotopy planning):
  // they are warm-started every cycle too, so they converge over a few cycles while the executed
  // band gets the full budget. <= 0: same as no_outer_iterations / no_inner_iterations.
  int no_outer_iterations_alternatives = 1;
  int no_inner_iterations_alternatives = 40;
  double penalty_epsilon = 0.05;     // ε of φ/χ: margin inside each bound
  double sigmoid_gain = 100.0;       // γ(u) = g u / (1 + |g u|), the paper's smooth sign
  double dt_min = 0.02;              // s, lower bound on every ΔT_k
  double ftol_rel = 1e-5;            // NLopt relative cost change that ends an inner loop early
  int lbfgs_storage = 6;             // L-BFGS correction pairs kept

  // --- Weights (teb_local_planner names; 0 removes the term) ---
  // The penalties are soft: at the optimum a limit is exceeded where its gradient balances the
  // time term's. teb_local_planner's weight_max_vel_x = 2 lets a 0.15 m segment overshoot by
  // ~0.09 m/s; 10 keeps velocities within ~0.03 m/s of the limit (tested), weight_obstacle = 100
  // keeps ρ_min within ~2 cm. Higher weights hold tighter but slow L-BFGS (ill-conditioning).
  double weight_max_vel_x = 10.0;
  double weight_max_vel_y = 10.0;
  double weight_max_vel_theta = 10.0;
  double weight_acc_lim_x = 5.0;
  double weight_acc_lim_y = 5.0;
  double weight_acc_lim_theta = 5.0;
  double weight_kinematics_nh = 1000.0;  // omnidirectional: small (e.g. 1) lets the band sidestep
  double weight_kinematics_forward_drive = 10.0;
  double weight_optimaltime = 1.0;
  double weight_obstacle = 100.0;
  double weight_inflation = 0.5;
  double weight_dynamic_obstacle = 100.0;
  double weight_dynamic_obstacle_inflation = 0.5;
  double weight_viapoint = 1.0;

  // --- Homotopy classes ---
  bool enable_homotopy_class_planning = true;
  int max_number_classes = 4;
  double selection_cost_hysteresis = 0.9;  // switch only if new cost < hysteresis × current cost
  double homotopy_obstacle_dist = 1.0;     // m, clusters closer than this to the path get detours
  double obstacle_cluster_dist = 0.7;      // m, points closer than this form one cluster (no gap
                                           //    the robot fits through: 2 × min_obstacle_dist)
  // --- Threads ---
  // The homotopy alternatives are optimised side by side on this many threads (<= 0: every
  // core); each band on its own, combined in a fixed order: the same plan for any count.
  int threads = 0;
};

/// Ok, or an error naming the bad parameter (used by TebPlanner::Create).
Result<void> Validate(const TebConfig& c);

/// Omnidirectional exactly when a lateral speed is allowed (max_vel_y > 0), as teb_local_planner
/// decides for holonomic robots; one knob, no separate mode field to disagree with it.
inline DriveMode DriveModeOf(const TebConfig& c) {
  return c.max_vel_y > 0.0 ? DriveMode::kOmnidirectional : DriveMode::kDifferential;
}

}  // namespace bipednav::planning
