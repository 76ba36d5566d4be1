#include "nav/navigator/teb_local_planner.hpp"

#include <cmath>

#include "nav/common/cost_values.hpp"

namespace bipednav::nav {

Result<std::shared_ptr<TebLocalPlanner>> TebLocalPlanner::Create(const planning::TebConfig& teb,
                                                                 const planning::CostGridObstacleConfig& obstacles,
                                                                 const TimeAwarePassingConfig& passing) {
  auto planner = planning::TebPlanner::Create(teb);
  if (!planner) return MakeError("local_planner: " + planner.error());
  auto extractor = planning::CostGridObstacleExtractor::Create(obstacles);
  if (!extractor) return MakeError("local_planner.obstacles: " + extractor.error());
  auto decider = planning::PassingDecider::Create(passing.decision);
  if (!decider) return MakeError(decider.error());
  auto head_on = planning::HeadOnOffset::Create(passing.head_on);
  if (!head_on) return MakeError("passing: " + head_on.error());
  auto stop = planning::StopInTime::Create(passing.stop);
  if (!stop) return MakeError("passing: " + stop.error());
  if (auto valid = Validate(passing.mask); !valid) return MakeError(valid.error());
  return std::shared_ptr<TebLocalPlanner>(
      new TebLocalPlanner(std::move(*planner), std::move(*extractor), std::move(*decider), std::move(*head_on), *stop, passing));
}

LocalPlan TebLocalPlanner::Compute(const Pose2D& pose, const Twist2D& velocity, const std::vector<Pose2D>& global_path,
                                   const Pose2D& goal, const PlanningInputs& world) {
  const StageTimer timer(world.timings, "local_planner");
  const std::vector<planning::Mover>& movers = world.movers;
  planning::TebInputs in;
  in.start = pose;
  in.start_velocity = velocity;
  in.goal = goal;
  in.global_path.reserve(global_path.size());
  for (const Pose2D& p : global_path) in.global_path.emplace_back(p.x, p.y);
  last_passing_ = planning::PassingResult{};
  last_head_on_ = planning::HeadOnShift{};
  const CostGrid* grid = world.local_costmap;
  if (config_.enabled) {
    bool is_final = false;
    const std::vector<Eigen::Vector2d> route =
        planning::LookaheadPath(in.global_path, pose, goal, config_.decision.lookahead, &is_final);
    last_passing_ = passing_.Decide(route, std::hypot(velocity.vx, velocity.vy), movers);
    // Crossing movers are planned around by time; the others (head-on, overtaking, standing)
    // stay in the costmap too, whose feasibility check keeps the band off where they are.
    std::vector<planning::Mover> crossing;
    for (std::size_t i = 0; i < movers.size(); ++i) {
      if (last_passing_.decisions[i].mode != planning::PassingMode::kPassSide) crossing.push_back(movers[i]);
    }
    if (world.local_costmap) {
      masked_ = *world.local_costmap;
      ClearMovers(masked_, crossing, config_.mask);
      grid = &masked_;
    }
    // Head-on movers: follow the route shifted to the side kept for the nearest one.
    const auto is_free = [grid](const Eigen::Vector2d& p) {
      if (grid == nullptr) return true;
      const auto cell = grid->geometry.WorldToCell(p.x(), p.y());
      return !cell || !cost::IsLethal(grid->At(*cell));  // beyond the local map: unknown, assumed free
    };
    last_head_on_ = head_on_.Shift(route, movers, is_free);
    if (last_head_on_.side != planning::PassSide::kNone) in.global_path = last_head_on_.route;
  }
  if (grid) in.obstacles = extractor_.Extract(*grid, pose);
  // With time-aware passing the local planner keeps a social margin from movers (head-on, overtaking).
  const double margin = config_.enabled ? config_.decision.social_margin : 0.0;
  for (const planning::Mover& m : movers) {
    in.obstacles.push_back(planning::TebObstacle{m.position, m.radius + margin, m.velocity});
  }
  in.local_costmap = grid;
  last_ = teb_.Plan(in);
  LocalPlan out;
  out.command = last_.command;
  switch (last_.status) {
    case planning::TebStatus::kOk: out.status = LocalPlanStatus::kOk; break;
    case planning::TebStatus::kGoalReached: out.status = LocalPlanStatus::kGoalReached; break;
    case planning::TebStatus::kNoFeasibleTrajectory: out.status = LocalPlanStatus::kNoFeasibleTrajectory; break;
    case planning::TebStatus::kInvalidInput: out.status = LocalPlanStatus::kInvalidInput; break;
  }
  if (config_.enabled && last_.status != planning::TebStatus::kInvalidInput) {
    if (out.status == LocalPlanStatus::kNoFeasibleTrajectory && last_passing_.yielding) {
      out.status = LocalPlanStatus::kOk;  // wait for the mover to pass
      out.command = Twist2D{};
    }
    const double speed = std::hypot(out.command.vx, out.command.vy);
    if (speed > last_passing_.speed_limit) {
      const double f = last_passing_.speed_limit / speed;
      out.command = Twist2D{f * out.command.vx, f * out.command.vy, f * out.command.wz};
    }
    out.command = stop_.Limit(pose, velocity, out.command, movers).command;
  }
  return out;
}

}  // namespace bipednav::nav
