// Timed-Elastic-Band local planner (Rösmann et al.; docs/architecture.md): follows the global
// path within max_global_plan_lookahead_dist, optimises one band per homotopy class (warm-started from the
// previous cycle), picks the cheapest collision-free one with hysteresis and returns the velocity
// command of its first segment. World (odometry/map) frame; commands in the body frame.
//
// Usage, once per control cycle (e.g. 10 Hz):
//   auto planner = TebPlanner::Create(config).value();
//   TebInputs in{robot_pose, robot_velocity, global_path, goal, obstacles, &local_costmap};
//   TebPlan plan = planner.Plan(in);
//   switch (plan.status) { kOk: send plan.command; kGoalReached: stop; kNoFeasibleTrajectory:
//                          stop and recover (e.g. back off), then call Plan again; }
// Obstacles: CostGridObstacleExtractor turns the local costmap's lethal cells into points; moving
// obstacles reported by the mapping are appended with their velocity. One planner instance per
// control loop (Plan mutates the warm-start state; not thread-safe). Deterministic: the bands
// are optimised on TebConfig::threads threads, each on its own, and compared in a fixed order.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/common/parallel_for.hpp"
#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"
#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/homotopy.hpp"
#include "nav/planning/teb/obstacle.hpp"
#include "nav/planning/teb/teb_config.hpp"

namespace bipednav::planning {

enum class TebStatus {
  kOk,                     // command follows the selected trajectory
  kGoalReached,            // within xy_goal_tolerance and yaw_goal_tolerance: command is zero
  kNoFeasibleTrajectory,   // every alternative collides (obstacles or costmap): command is zero
  kInvalidInput,           // non-finite pose/velocity/path: command is zero
};

struct TebInputs {
  Pose2D start;                               // robot pose, world frame
  Twist2D start_velocity;                     // measured robot velocity, body frame
  std::vector<Eigen::Vector2d> global_path;   // world-frame waypoints towards the goal (may be empty)
  Pose2D goal;                                // final goal pose (its yaw is the end orientation)
  ObstacleList obstacles;                     // static points/circles and moving obstacles
  const CostGrid* local_costmap = nullptr;    // optional, for the feasibility check
};

struct TebTrajectory {
  std::vector<TimedPose> poses;  // world frame, t from now
  double cost = 0.0;             // objective value f(b) after optimisation
  bool feasible = false;         // collision-free (obstacles and costmap)
  HomotopySignature signature;   // winding angles w.r.t. the current obstacle clusters
};

struct TebPlan {
  TebStatus status = TebStatus::kInvalidInput;
  Twist2D command;                          // body frame: vx, vy (0 in differential mode), wz
  int selected = -1;                        // index into alternatives, −1 if none
  std::vector<TebTrajectory> alternatives;  // one per homotopy class, after optimisation
  int evaluations = 0;                      // NLopt objective evaluations this cycle

  const TebTrajectory* Selected() const { return selected >= 0 ? &alternatives[selected] : nullptr; }
};

class TebPlanner {
 public:
  static Result<TebPlanner> Create(const TebConfig& config);

  TebPlan Plan(const TebInputs& inputs);
  /// Forgets the warm start (all bands and the selected class).
  void Reset();
  const TebConfig& config() const { return config_; }

 private:
  struct Tracked {
    Band band;
    HomotopySignature signature;
    double cost = 0.0;
    bool feasible = false;
    int infeasible_cycles = 0;  // consecutive cycles without a collision-free optimum
    int id = 0;
  };
  // A band that stays infeasible this many cycles is dropped (re-initialised): the warm start
  // lets a band pushed out of an obstacle finish the job, the limit escapes bad local minima.
  static constexpr int kMaxInfeasibleCycles = 3;
  explicit TebPlanner(const TebConfig& c) : config_(c), pool_(std::make_unique<ParallelFor>(c.threads)) {}
  void AddBand(Band band, const std::vector<ObstacleCluster>& clusters);

  TebConfig config_;
  std::unique_ptr<ParallelFor> pool_;  // optimises the bands side by side (a pointer: it cannot move)
  std::vector<Tracked> bands_;
  int selected_id_ = -1;
  int next_id_ = 0;
};

/// The part of the global path the band follows: from the path point nearest the robot, at most
/// lookahead metres along the path; starts with the robot position. `is_final` tells whether it
/// ends at the last path point (the goal). An empty path means a straight line to the goal.
std::vector<Eigen::Vector2d> LookaheadPath(const std::vector<Eigen::Vector2d>& global_path,
                                       const Pose2D& start, const Pose2D& goal, double lookahead,
                                       bool* is_final);

/// LocalPlan with lookahead max_global_plan_lookahead_dist, except that a local goal (not the
/// final goal) closer than min_obstacle_dist + ε to an obstacle is moved further along the path
/// until clear (up to twice the lookahead), or else back towards the robot.
std::vector<Eigen::Vector2d> ClearLookaheadPath(const TebInputs& in, const TebConfig& c, bool* is_final);

}  // namespace bipednav::planning
