#include "nav/navigator/dstar_global_planner.hpp"

#include <cmath>

namespace bipednav::nav {

Result<std::shared_ptr<DStarGlobalPlanner>> DStarGlobalPlanner::Create(const planning::DStarLiteConfig& p,
                                                                       const planning::PathSmootherConfig& s) {
  auto planner = planning::DStarLite::Create(p);
  if (!planner) return MakeError("global_planner: " + planner.error());
  auto smoother = planning::PathSmoother::Create(s);
  if (!smoother) return MakeError("global_planner.smoother: " + smoother.error());
  return std::shared_ptr<DStarGlobalPlanner>(new DStarGlobalPlanner(std::move(*planner), std::move(*smoother)));
}

void DStarGlobalPlanner::OnMapUpdate(const CostGrid& map, const MapChange& change) {
  if (!have_map_) {
    planner_.SetMap(map);
    have_map_ = true;
    if (have_goal_) planner_.SetGoal(goal_.x, goal_.y);
    return;
  }
  if (change.geometry_changed || !change.changed_cells.empty()) planner_.ApplyMapChange(map, change);
}

void DStarGlobalPlanner::SetGoal(const Pose2D& goal) {
  goal_ = goal;
  have_goal_ = true;
  if (have_map_) planner_.SetGoal(goal.x, goal.y);
}

GlobalPlan DStarGlobalPlanner::Plan(const Pose2D& start, const PlanningInputs& world) {
  const StageTimer timer(world.timings, "global_planner");
  GlobalPlan plan;
  if (!have_map_ || !have_goal_) {
    plan.status = have_map_ ? PlanStatus::kNoGoal : PlanStatus::kNoMap;
    return plan;
  }
  planner_.SetStart(start.x, start.y);
  last_ = planner_.ComputePlan();
  plan.status = last_.status;  // D* Lite's status, passed on as it is
  if (plan.status != PlanStatus::kOk) return plan;
  std::vector<Eigen::Vector2d> points = smoother_.Smooth(planner_.map(), last_.cells);
  if (points.empty()) {
    plan.status = PlanStatus::kNoPath;
    return plan;
  }
  // The path runs from the robot's own position (not its cell centre) to the exact goal.
  points.front() = Eigen::Vector2d(start.x, start.y);
  if (!last_.goal_snapped) points.back() = Eigen::Vector2d(goal_.x, goal_.y);
  plan.cost = last_.cost;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Pose2D p{points[i].x(), points[i].y(), goal_.yaw};
    if (i + 1 < points.size()) p.yaw = std::atan2(points[i + 1].y() - points[i].y(), points[i + 1].x() - points[i].x());
    plan.path.push_back(p);
  }
  return plan;
}

}  // namespace bipednav::nav
