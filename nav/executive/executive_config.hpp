// Configuration of the navigation Executive. Names follow Move Base Flex (planner_frequency,
// controller_frequency, planner_patience, controller_patience, recovery_enabled) and
// move_base / teb_local_planner (xy_goal_tolerance, yaw_goal_tolerance). Units: s, Hz, m, rad.
#pragma once

#include "nav/common/result.hpp"

namespace bipednav::nav {

struct ExecutiveConfig {
  // --- Stage rates on sim time (paper Sec. III: D* Lite replans at 5 Hz, TEB at 10 Hz) ---
  double planner_frequency = 5.0;      // Hz, > 0: periodic global replanning
  double controller_frequency = 10.0;  // Hz, > 0: local planner; the command is held in between

  // --- Patience (MBF): how long to wait for a valid plan / command before giving up ---
  // 10 s covers the paper's sim-2 blockage (blocked at t ≈ 6 s, viable again at t ≈ 12 s).
  double planner_patience = 10.0;     // s since the last valid global plan of this goal
  double controller_patience = 10.0;  // s since the last valid local command of this goal

  // --- Default goal tolerances (paper success criterion), used by SetGoal(pose) ---
  double xy_goal_tolerance = 0.2;   // m
  double yaw_goal_tolerance = 0.2;  // rad

  // --- Final approach: within xy tolerance but yaw off ---
  // true: the executive rotates in place itself (vx = vy = 0,
  //   wz = clamp(rotate_gain · yaw_error, ±[min_rotate_vel, max_vel_theta]));
  // false: keep calling the local planner (it must then handle the final orientation).
  bool rotate_in_place_at_goal = true;
  double rotate_gain = 1.0;       // 1/s
  double max_vel_theta = 1.0;     // rad/s, the robot's yaw-rate limit: TEB's max_vel_theta (nav.max_vel_theta sets both)
  double min_rotate_vel = 0.1;    // rad/s, so the last few degrees do not stall
  // Closer to the goal than this (m) but outside the xy tolerance, and with the straight line to
  // the goal free for the footprint (FreeSpaceOracle), the executive drives there itself: turn
  // towards the goal (wz = rotate_gain · bearing error, as above) and walk at approach_speed
  // once the bearing error is under approach_max_bearing. An elastic band whose end is pinned
  // at a goal in a tight spot (a corner 0.5 m from two walls) is pushed back by the obstacle
  // terms and stalls there. 0 disables.
  double approach_distance = 0.4;      // m
  double approach_speed = 0.15;        // m/s
  double approach_max_bearing = 0.3;   // rad

  // --- Recovery (the paper's robot: stop, back away slowly through known-free space, replan) ---
  bool recovery_enabled = true;
  int max_recoveries = 10;                    // per goal; < 0: unlimited. When used up, the
                                              // executive just stops and waits for patience.
  double recovery_stop_duration = 0.5;        // s of zero command before backing off
  double recovery_backoff_speed = 0.1;        // m/s, backwards (positive number)
  double recovery_backoff_max_distance = 0.5; // m from where the recovery started
  double recovery_backoff_check_distance = 0.3;  // m asked of FreeSpaceOracle::IsFreeBehind
  // The back-off phase also ends after 2 · max_distance / speed seconds (robot not moving).

  // --- Replan accounting ---
  // An accepted plan counts as a "replan" (metrics) when one of its poses is farther than this
  // from the previous path's polyline, i.e. the route changed (not just the robot moved on).
  double replan_route_change_distance = 0.3;  // m
};

/// Ok, or an error naming the first bad field.
Result<void> Validate(const ExecutiveConfig& config);

}  // namespace bipednav::nav
