// Abstract interfaces the Executive drives (Move Base Flex's planner / controller / recovery
// plugin split). The integrator adapts the real modules to these: D* Lite → GlobalPlanner,
// TEB → LocalPlanner, a costmap query → FreeSpaceOracle. Nothing here depends on them.
// What the planners see of the world arrives with each call as one PlanningInputs value, built
// by the integrator for the control cycle and handed down Executive::Tick (as Nav2 hands its
// controller one view per cycle): no planner keeps a pointer into the maps between ticks.
// Frames: every pose is in the world (odometry/map) frame; velocities in the body frame
// (x forward, y left), m, s, rad as in nav/common/pose2d.hpp.
#pragma once

#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/common/plan_status.hpp"
#include "nav/common/pose2d.hpp"
#include "nav/common/stage_timer.hpp"
#include "nav/planning/passing/passing_decision.hpp"

namespace bipednav::nav {

/// One control cycle's view of the world for the planners. Built by the integrator before
/// Executive::Tick and passed down to every planner call of that tick; the executive itself
/// never reads it. Views: valid for that Tick only.
struct PlanningInputs {
  const CostGrid* local_costmap = nullptr;  // odometry frame; null before the first local map
  std::vector<planning::Mover> movers;      // tracked movers, positions predicted to the tick's time
  StageTimings* timings = nullptr;          // where the planners time themselves (StageTimer); null: untimed
  double stamp = 0.0;                       // s, the tick's time (the navigator's clock)
};

struct GlobalPlan {
  // kOk: path holds at least one pose from (near) the start to the goal; every other status
  // (nav/common/plan_status.hpp) says why there is none and reaches the executive's outcome.
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Pose2D> path;  // world frame, start first, goal last; empty unless kOk
  double cost = 0.0;         // planner-specific path cost (informational only)
};

/// Global planner, called at planner_frequency and on demand (new goal, recovery).
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  /// Called once per goal, before the first Plan for it (also on preemption).
  virtual void SetGoal(const Pose2D& goal) = 0;
  /// Plans from `start` to the last goal given. A kOk plan with an empty path counts as kNoPath.
  virtual GlobalPlan Plan(const Pose2D& start, const PlanningInputs& world) = 0;
};

enum class LocalPlanStatus {
  kOk,                    // command is valid
  kGoalReached,           // the planner thinks the goal is reached; command (zero) is valid
  kNoFeasibleTrajectory,  // every candidate collides: triggers the executive's recovery
  kInvalidInput,          // bad pose/path: treated like kNoFeasibleTrajectory
};

struct LocalPlan {
  LocalPlanStatus status = LocalPlanStatus::kNoFeasibleTrajectory;
  Twist2D command;  // body frame; ignored unless status is kOk or kGoalReached
};

/// Local planner (controller), called at controller_frequency while following a path.
class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  /// pose: world frame; velocity: measured, body frame; global_path: the current global plan;
  /// goal: the final goal pose; world: this tick's costmap and movers.
  virtual LocalPlan Compute(const Pose2D& pose, const Twist2D& velocity,
                            const std::vector<Pose2D>& global_path, const Pose2D& goal,
                            const PlanningInputs& world) = 0;
  /// Drops any warm start; called when a new goal is set. Default: nothing to drop.
  virtual void Reset() {}
};

/// What the back-off recovery and the final approach need to know about the map.
class FreeSpaceOracle {
 public:
  virtual ~FreeSpaceOracle() = default;
  /// True when the robot at `pose` can move straight backwards by `distance` metres (along
  /// −x of its body frame) through KNOWN free space (unknown space counts as not free), on
  /// this tick's map in `world`.
  virtual bool IsFreeBehind(const Pose2D& pose, double distance, const PlanningInputs& world) = 0;
  /// True when the robot's footprint moved straight from `from` to `to` (world frame, both ends
  /// included) stays in KNOWN free space on this tick's map (the final approach's question).
  virtual bool IsSegmentFree(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const PlanningInputs& world) = 0;
};

}  // namespace bipednav::nav
