// Value types of the Executive: states, outcome codes (after Move Base Flex's MoveBase / GetPath /
// ExePath result codes), transition events, per-tick output and metric counters.
#pragma once

#include <string>
#include <vector>

#include "nav/common/pose2d.hpp"
#include "nav/executive/planner_interfaces.hpp"

namespace bipednav::nav {

enum class ExecutiveState {
  kIdle,        // no goal (initially, and after Cancel)
  kPlanning,    // goal set, no valid global path yet: command is zero
  kFollowing,   // executing the global path with the local planner (or rotating at the goal)
  kRecovering,  // stop → back off → replan (see RecoveryPhase)
  kSucceeded,   // terminal: goal reached within tolerance
  kFailed,      // terminal: see Outcome
};

enum class RecoveryPhase {
  kNone,        // not recovering
  kStopping,    // zero command for recovery_stop_duration
  kBackingOff,  // vx = −recovery_backoff_speed while free behind and under the max distance
  kReplanning,  // zero command, fresh global plan, waiting for a valid local command
};

/// Outcome of the current goal. Names follow Move Base Flex where a counterpart exists
/// (mbf_msgs MoveBase/GetPath/ExePath results); ToString gives the MBF-style upper-case name.
enum class Outcome {
  kNone,         // "NONE": no goal yet or goal still running
  kSuccess,      // "SUCCESS": within xy and yaw tolerance
  kCanceled,     // "CANCELED": Cancel() was called while the goal was active
  kInvalidGoal,  // "INVALID_GOAL": non-finite goal pose or non-positive tolerances
  // planner_patience exceeded: one outcome per failing PlanStatus (the last one seen)
  kNoPathFound,     // "NO_PATH_FOUND": kNoPath
  kBlockedStart,    // "BLOCKED_START": kStartBlocked
  kBlockedGoal,     // "BLOCKED_GOAL": kGoalBlocked
  kStartOutsideMap, // "START_OUTSIDE_MAP": kStartOutsideMap
  kGoalOutsideMap,  // "GOAL_OUTSIDE_MAP": kGoalOutsideMap
  kNotInitialized,  // "NOT_INITIALIZED": kNoMap, kNoGoal, kNoStart (the planner had nothing to plan on)
  kNoValidCmd,   // "NO_VALID_CMD": controller_patience exceeded without a valid local command
};

const char* ToString(ExecutiveState state);
const char* ToString(RecoveryPhase phase);
const char* ToString(Outcome outcome);
const char* ToString(LocalPlanStatus status);

/// A state transition (or a notable non-transition such as a preemption), for the integrator
/// to log. `time` is the sim time of the Tick that caused it (or of the last Tick, for
/// SetGoal/Cancel called between ticks).
struct ExecutiveEvent {
  double time = 0.0;
  ExecutiveState from = ExecutiveState::kIdle;
  ExecutiveState to = ExecutiveState::kIdle;
  std::string reason;
};

/// Cumulative counters over the Executive's life (all goals), for the metrics file.
struct ExecutiveCounters {
  int planner_calls = 0;     // GlobalPlanner::Plan calls
  int plans_ok = 0;          // of which returned a usable path
  int replans = 0;           // accepted plans, not the first of a goal, whose route moved by more
                             // than replan_route_change_distance from the previous path
  int controller_calls = 0;  // LocalPlanner::Compute calls
  int recoveries = 0;        // recovery episodes started
  int preemptions = 0;       // SetGoal while a goal was active
  int goals_succeeded = 0;
};

struct ExecutiveOutput {
  Twist2D command;  // body frame; send to the walking controller every tick
  ExecutiveState state = ExecutiveState::kIdle;
  RecoveryPhase recovery_phase = RecoveryPhase::kNone;
  Outcome outcome = Outcome::kNone;  // final once state is kSucceeded/kFailed (or Cancel)
  bool replanned = false;            // a new global path was accepted this tick
  bool route_changed = false;        // ... and it counted as a replan (see ExecutiveCounters)
  bool planner_ran = false;          // GlobalPlanner::Plan was called this tick
  bool controller_ran = false;       // the control stage ran this tick (planner or rotation)
  std::vector<ExecutiveEvent> events;  // transitions since the previous Tick, oldest first
};

}  // namespace bipednav::nav
