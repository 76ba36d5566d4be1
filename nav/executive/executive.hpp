// Navigation executive in the manner of Move Base Flex: get path (GlobalPlanner), execute path
// (LocalPlanner), recover (stop → back off through known-free space → replan), with patience
// limits and MBF-style outcome codes. Pure logic on sim time: no clocks, threads or logging;
// transitions are reported as ExecutiveOutput::events for the integrator to log.
//
// Usage (one call per simulation/control tick, `now` non-decreasing, seconds):
//   auto exec = Executive::Create(config, global, local, oracle).value();
//   exec.SetGoal(goal, 0.2, 0.2);                       // any time: preempts the current goal
//   ExecutiveOutput out = exec.Tick(now, pose, velocity, world);  // world-frame pose, body-frame
//                                                   // velocity, this cycle's PlanningInputs
//   walker.Command(out.command);                          // held between controller ticks
//   if (out.state == ExecutiveState::kSucceeded || out.state == ExecutiveState::kFailed) ...
//
// Per tick, in order:
//  1. goal check (every tick, any active state): distance(pose, goal) <= xy tolerance and
//     |yaw error| <= yaw tolerance → kSucceeded / SUCCESS, zero command;
//  2. global planner at planner_frequency, or at once after SetGoal or when a recovery enters
//     its replanning phase. A failed plan invalidates the current path; in kFollowing it starts a
//     recovery. No valid plan for planner_patience since the goal started or the last valid plan
//     → kFailed with the outcome of the last planner status (NO_PATH_FOUND, BLOCKED_START,
//     BLOCKED_GOAL, START_OUTSIDE_MAP, GOAL_OUTSIDE_MAP, NOT_INITIALIZED; executive_types.hpp).
//  3. control stage at controller_frequency (and at once when a path first becomes available):
//     within xy tolerance with rotate_in_place_at_goal → rotate in place; otherwise the local
//     planner. An invalid command (kNoFeasibleTrajectory / kInvalidInput) starts a recovery
//     (zero command if none is left). No valid command for controller_patience since following
//     began or the last valid command → kFailed / NO_VALID_CMD.
// Recovery (state kRecovering): kStopping (zero command, recovery_stop_duration) → kBackingOff
// (vx = −recovery_backoff_speed while FreeSpaceOracle::IsFreeBehind(pose,
// recovery_backoff_check_distance), until recovery_backoff_max_distance from the start of the
// recovery; the local planner is probed at controller rate and the first valid command ends the
// recovery) → kReplanning (zero command, immediate global replan, probe the local planner at
// controller rate until a valid command, or patience ends the goal). Probes need a valid path.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"
#include "nav/executive/executive_config.hpp"
#include "nav/executive/executive_types.hpp"
#include "nav/executive/planner_interfaces.hpp"
#include "nav/executive/rate_gate.hpp"

namespace bipednav::nav {

// The goal the executive drives to: a world-frame pose and the tolerances it is judged by.
struct ExecutiveGoal {
  Pose2D pose;                 // world frame
  double xy_tolerance = 0.2;   // m
  double yaw_tolerance = 0.2;  // rad
};

class Executive {
 public:
  /// Fails on an invalid config or a null planner/oracle. The executive shares ownership.
  static Result<Executive> Create(const ExecutiveConfig& config,
                                  std::shared_ptr<GlobalPlanner> global_planner,
                                  std::shared_ptr<LocalPlanner> local_planner,
                                  std::shared_ptr<FreeSpaceOracle> free_space);

  /// Sets (or replaces = preempts) the goal; the next Tick plans for it at once. Returns false
  /// and ends in kFailed / INVALID_GOAL on a non-finite pose or non-positive tolerances.
  bool SetGoal(const Pose2D& goal, double xy_tolerance, double yaw_tolerance);
  /// Same with the config's default tolerances.
  bool SetGoal(const Pose2D& goal);
  /// Stops the current goal: state kIdle, outcome CANCELED (if a goal was active), zero command.
  void Cancel();

  /// Advances the executive to sim time `now` (s) with the robot's world-frame pose and measured
  /// body-frame velocity; returns the command to send and the state. `world` is handed to every
  /// planner and oracle call of this tick (planner_interfaces.hpp) and not kept.
  ExecutiveOutput Tick(double now, const Pose2D& pose, const Twist2D& velocity, const PlanningInputs& world);

  ExecutiveState state() const { return state_; }
  RecoveryPhase recovery_phase() const { return phase_; }
  Outcome outcome() const { return outcome_; }
  const ExecutiveGoal& goal() const { return goal_; }
  const std::vector<Pose2D>& path() const { return path_; }  // current global path (maybe stale)
  bool path_valid() const { return path_valid_; }
  const ExecutiveCounters& counters() const { return counters_; }
  const std::string& last_reason() const { return last_reason_; }  // of the latest transition
  const ExecutiveConfig& config() const { return config_; }

 private:
  Executive(const ExecutiveConfig& config, std::shared_ptr<GlobalPlanner> global_planner,
            std::shared_ptr<LocalPlanner> local_planner, std::shared_ptr<FreeSpaceOracle> oracle);

  bool Active() const;
  void Transition(ExecutiveState to, std::string reason);
  void Finish(ExecutiveState to, Outcome outcome, std::string reason);
  void StartRecoveryOrStop(double now, const Pose2D& pose, const std::string& why);
  void RunPlanner(double now, const Pose2D& pose, const PlanningInputs& world, ExecutiveOutput& out);
  void RunFollowing(double now, const Pose2D& pose, const Twist2D& velocity, const PlanningInputs& world,
                    ExecutiveOutput& out);
  void RunRecovery(double now, const Pose2D& pose, const Twist2D& velocity, const PlanningInputs& world,
                   ExecutiveOutput& out);
  // Calls the local planner (or rotates in place); true when it produced a valid command.
  /// The executive's own straight approach near the goal (approach_distance); false when it
  /// does not apply (too far, or the straight line is not free).
  bool FinalApproach(const Pose2D& pose, const PlanningInputs& world, Twist2D& command);
  bool ComputeCommand(const Pose2D& pose, const Twist2D& velocity, const PlanningInputs& world,
                      Twist2D& command, ExecutiveOutput& out, std::string& failure);
  void SetPhase(RecoveryPhase phase, double now, const std::string& reason);

  ExecutiveConfig config_;
  std::shared_ptr<GlobalPlanner> global_;
  std::shared_ptr<LocalPlanner> local_;
  std::shared_ptr<FreeSpaceOracle> oracle_;
  RateGate planner_gate_;
  RateGate controller_gate_;

  ExecutiveState state_ = ExecutiveState::kIdle;
  RecoveryPhase phase_ = RecoveryPhase::kNone;
  Outcome outcome_ = Outcome::kNone;
  ExecutiveGoal goal_;
  bool goal_started_ = false;  // false until the first Tick after SetGoal
  std::vector<Pose2D> path_;
  bool path_valid_ = false;
  bool first_plan_of_goal_ = true;
  PlanStatus last_plan_status_ = PlanStatus::kOk;
  double last_plan_ok_time_ = 0.0;
  double last_cmd_ok_time_ = 0.0;
  int goal_recoveries_ = 0;
  Twist2D held_command_;
  Pose2D recovery_start_pose_;
  double phase_start_time_ = 0.0;
  double now_ = 0.0;
  ExecutiveCounters counters_;
  std::string last_reason_;
  std::vector<ExecutiveEvent> pending_events_;
};

}  // namespace bipednav::nav
