#include "nav/navigator/teb_local_planner.hpp"

#include <chrono>

namespace bipednav::nav {

Result<std::shared_ptr<TebLocalPlanner>> TebLocalPlanner::Create(const planning::TebConfig& teb,
                                                                 const planning::CostGridObstacleConfig& obstacles) {
  auto planner = planning::TebPlanner::Create(teb);
  if (!planner) return MakeError("local_planner: " + planner.error());
  auto extractor = planning::CostGridObstacleExtractor::Create(obstacles);
  if (!extractor) return MakeError("local_planner.obstacles: " + extractor.error());
  return std::shared_ptr<TebLocalPlanner>(new TebLocalPlanner(std::move(*planner), std::move(*extractor)));
}

LocalPlan TebLocalPlanner::Compute(const Pose2D& pose, const Twist2D& velocity, const std::vector<Pose2D>& global_path,
                                   const Pose2D& goal) {
  const auto t0 = std::chrono::steady_clock::now();
  ++calls_;
  planning::TebInputs in;
  in.start = pose;
  in.start_velocity = velocity;
  in.goal = goal;
  in.global_path.reserve(global_path.size());
  for (const Pose2D& p : global_path) in.global_path.emplace_back(p.x, p.y);
  if (costmap_) in.obstacles = extractor_.Extract(*costmap_, pose);
  in.obstacles.insert(in.obstacles.end(), moving_.begin(), moving_.end());
  in.local_costmap = costmap_;
  last_ = teb_.Plan(in);
  last_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  LocalPlan out;
  out.command = last_.command;
  switch (last_.status) {
    case planning::TebStatus::kOk: out.status = LocalPlanStatus::kOk; break;
    case planning::TebStatus::kGoalReached: out.status = LocalPlanStatus::kGoalReached; break;
    case planning::TebStatus::kNoFeasibleTrajectory: out.status = LocalPlanStatus::kNoFeasibleTrajectory; break;
    case planning::TebStatus::kInvalidInput: out.status = LocalPlanStatus::kInvalidInput; break;
  }
  return out;
}

}  // namespace bipednav::nav
