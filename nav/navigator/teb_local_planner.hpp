// LocalPlanner (executive interface) on the Timed-Elastic-Band planner over the local costmap:
// obstacles are the local map's lethal cells near the robot (CostGridObstacleExtractor) plus the
// tracked moving obstacles with their velocities (SetMovingObstacles), the
// local costmap itself serves the feasibility check, and the band follows the global path.
// Frame: odometry; command: body frame.
#pragma once

#include <memory>

#include "nav/executive/planner_interfaces.hpp"
#include "nav/planning/teb/costgrid_obstacles.hpp"
#include "nav/planning/teb/teb_planner.hpp"

namespace bipednav::nav {

class TebLocalPlanner final : public LocalPlanner {
 public:
  static Result<std::shared_ptr<TebLocalPlanner>> Create(const planning::TebConfig& teb,
                                                         const planning::CostGridObstacleConfig& obstacles);

  /// The local costmap the next Compute() plans on (must outlive the call).
  void SetLocalCostmap(const CostGrid* grid) { costmap_ = grid; }
  /// Tracked moving obstacles for the next Compute() (positions at the Compute() time, velocity
  /// set): TEB predicts them along the band (term_dynamic_obstacle.hpp) in addition to the
  /// costmap's cells, which still hold where they are now.
  void SetMovingObstacles(planning::ObstacleList moving) { moving_ = std::move(moving); }

  LocalPlan Compute(const Pose2D& pose, const Twist2D& velocity, const std::vector<Pose2D>& global_path,
                    const Pose2D& goal) override;
  void Reset() override { teb_.Reset(); }

  const planning::TebPlan& last_plan() const { return last_; }
  /// Number of Compute() calls and the wall time of the last one (ms).
  long calls() const { return calls_; }
  double last_compute_ms() const { return last_ms_; }

 private:
  TebLocalPlanner(planning::TebPlanner teb, planning::CostGridObstacleExtractor extractor)
      : teb_(std::move(teb)), extractor_(std::move(extractor)) {}
  planning::TebPlanner teb_;
  planning::CostGridObstacleExtractor extractor_;
  const CostGrid* costmap_ = nullptr;
  planning::ObstacleList moving_;
  planning::TebPlan last_;
  long calls_ = 0;
  double last_ms_ = 0.0;
};

}  // namespace bipednav::nav
