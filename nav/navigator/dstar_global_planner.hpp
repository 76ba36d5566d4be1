// GlobalPlanner (executive interface) on D* Lite over the global costmap: SetGoal starts a new
// search, Plan moves the start (k_m grows) and repairs incrementally from the map changes fed in
// with OnMapUpdate(); the cell path is then short-cut by the PathSmoother (never through
// inscribed or lethal cells) and turned into poses whose yaw points along the path (the last pose
// carries the goal's yaw). Frame: odometry, metres.
#pragma once

#include <memory>

#include "nav/executive/planner_interfaces.hpp"
#include "nav/planning/dstar/dstar_lite.hpp"
#include "nav/planning/dstar/path_smoother.hpp"

namespace bipednav::nav {

class DStarGlobalPlanner final : public GlobalPlanner {
 public:
  static Result<std::shared_ptr<DStarGlobalPlanner>> Create(const planning::DStarLiteConfig& planner,
                                                            const planning::PathSmootherConfig& smoother);

  /// Feeds one global map update (the first call hands over the whole map).
  void OnMapUpdate(const CostGrid& map, const MapChange& change);

  void SetGoal(const Pose2D& goal) override;
  /// D* Lite plans on its own copy of the global map (fed by OnMapUpdate); of `world` only the
  /// timings are used (stage "global_planner": search + smoothing).
  GlobalPlan Plan(const Pose2D& start, const PlanningInputs& world) override;


 private:
  DStarGlobalPlanner(planning::DStarLite planner, planning::PathSmoother smoother)
      : planner_(std::move(planner)), smoother_(std::move(smoother)) {}
  planning::DStarLite planner_;
  planning::PathSmoother smoother_;
  bool have_map_ = false;
  bool have_goal_ = false;
  Pose2D goal_;
  planning::PlanResult last_;
};

}  // namespace bipednav::nav
