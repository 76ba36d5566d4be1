#include "nav/executive/executive_types.hpp"

namespace bipednav::nav {

const char* ToString(ExecutiveState state) {
  switch (state) {
    case ExecutiveState::kIdle: return "idle";
    case ExecutiveState::kPlanning: return "planning";
    case ExecutiveState::kFollowing: return "following";
    case ExecutiveState::kRecovering: return "recovering";
    case ExecutiveState::kSucceeded: return "succeeded";
    case ExecutiveState::kFailed: return "failed";
  }
  return "unknown";
}

const char* ToString(RecoveryPhase phase) {
  switch (phase) {
    case RecoveryPhase::kNone: return "none";
    case RecoveryPhase::kStopping: return "stopping";
    case RecoveryPhase::kBackingOff: return "backing_off";
    case RecoveryPhase::kReplanning: return "replanning";
  }
  return "unknown";
}

const char* ToString(Outcome outcome) {
  switch (outcome) {
    case Outcome::kNone: return "NONE";
    case Outcome::kSuccess: return "SUCCESS";
    case Outcome::kCanceled: return "CANCELED";
    case Outcome::kInvalidGoal: return "INVALID_GOAL";
    case Outcome::kNoPathFound: return "NO_PATH_FOUND";
    case Outcome::kBlockedStart: return "BLOCKED_START";
    case Outcome::kBlockedGoal: return "BLOCKED_GOAL";
    case Outcome::kStartOutsideMap: return "START_OUTSIDE_MAP";
    case Outcome::kGoalOutsideMap: return "GOAL_OUTSIDE_MAP";
    case Outcome::kNotInitialized: return "NOT_INITIALIZED";
    case Outcome::kNoValidCmd: return "NO_VALID_CMD";
  }
  return "UNKNOWN";
}

const char* ToString(LocalPlanStatus status) {
  switch (status) {
    case LocalPlanStatus::kOk: return "ok";
    case LocalPlanStatus::kGoalReached: return "goal_reached";
    case LocalPlanStatus::kNoFeasibleTrajectory: return "no_feasible_trajectory";
    case LocalPlanStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

}  // namespace bipednav::nav
