// The global planner's status, one vocabulary from D* Lite (nav/planning/dstar/dstar_lite.hpp)
// through the executive's GlobalPlanner interface (nav/executive/planner_interfaces.hpp) to its
// outcome codes (nav/executive/executive_types.hpp): no status is folded into another on the way.
#pragma once

namespace bipednav {

enum class PlanStatus {
  kOk,               // a path was found
  kNoPath,           // start and goal are valid but not connected (the executive should recover)
  kStartBlocked,     // the start cell is untraversable and no traversable cell within max_snap_distance
  kGoalBlocked,      // the goal cell is untraversable and no traversable cell within max_snap_distance
  kNoGoal,           // SetGoal was never called
  kNoStart,          // SetStart was never called
  kNoMap,            // SetMap was never called
  kStartOutsideMap,  // the start position lies outside the map
  kGoalOutsideMap,   // the goal position lies outside the map
};

/// snake_case name ("start_outside_map").
inline const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kStartBlocked: return "start_blocked";
    case PlanStatus::kGoalBlocked: return "goal_blocked";
    case PlanStatus::kNoGoal: return "no_goal";
    case PlanStatus::kNoStart: return "no_start";
    case PlanStatus::kNoMap: return "no_map";
    case PlanStatus::kStartOutsideMap: return "start_outside_map";
    case PlanStatus::kGoalOutsideMap: return "goal_outside_map";
  }
  return "unknown";
}

}  // namespace bipednav
