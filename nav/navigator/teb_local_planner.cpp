#include "nav/navigator/teb_local_planner.hpp"

#include <cmath>

#include "nav/common/cost_values.hpp"

namespace bipednav::nav {
namespace {

constexpr double kHoldReached = 0.1;           // m; closer to the hold point the robot stands
constexpr double kHoldHeadingTolerance = 0.05; // rad
constexpr double kHoldTurnGain = 1.5;          // 1/s, turn rate per radian of heading error

}  // namespace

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
  auto bounded = planning::BoundedCrossing::Create(passing.bounded);
  if (!bounded) return MakeError("passing: " + bounded.error());
  auto evasion = planning::Evasion::Create(passing.evade);
  if (!evasion) return MakeError("passing: " + evasion.error());
  if (auto valid = Validate(passing.mask); !valid) return MakeError(valid.error());
  return std::shared_ptr<TebLocalPlanner>(new TebLocalPlanner(std::move(*planner), std::move(*extractor),
                                                              std::move(*decider), std::move(*head_on), *stop,
                                                              std::move(*bounded), *evasion, passing));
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
  last_bounded_ = planning::BoundedCrossingPlan{};
  const bool evading_before = last_evasion_.evading;
  last_evasion_ = planning::EvasionResult{};
  const CostGrid* grid = world.local_costmap;
  if (config_.enabled) {
    bool is_final = false;
    std::vector<Eigen::Vector2d> route =
        planning::LookaheadPath(in.global_path, pose, goal, config_.decision.lookahead, &is_final);
    const double speed = std::hypot(velocity.vx, velocity.vy);
    // A pacer's wall-to-wall track across the route: a lane beside it, and through behind it.
    if ((config_.bounded_crossing || config_.evasion) && world.local_costmap) {
      walls_ = *world.local_costmap;
      ClearMovers(walls_, movers, config_.mask);
    }
    if (config_.bounded_crossing && world.local_costmap) {
      last_bounded_ = bounded_.Plan(route, pose.yaw, speed, movers, walls_, world.stamp);
      if (last_bounded_.active) route = last_bounded_.route;
    }
    const auto handled = [&](const planning::Mover& m) { return last_bounded_.active && m.id == last_bounded_.mover_id; };
    std::vector<planning::Mover> others;
    for (const planning::Mover& m : movers)
      if (!handled(m)) others.push_back(m);
    last_passing_ = passing_.Decide(route, speed, others);
    if (last_bounded_.active && !last_bounded_.go) last_passing_.yielding = true;
    // Crossing movers are planned around by time; the others (head-on, overtaking, standing)
    // stay in the costmap too, whose feasibility check keeps the band off where they are.
    std::vector<planning::Mover> crossing;
    for (std::size_t i = 0; i < others.size(); ++i) {
      if (last_passing_.decisions[i].mode != planning::PassingMode::kPassSide) crossing.push_back(others[i]);
    }
    for (const planning::Mover& m : movers)
      if (handled(m)) crossing.push_back(m);
    if (world.local_costmap) {
      masked_ = *world.local_costmap;
      ClearMovers(masked_, crossing, config_.mask);
      if (last_bounded_.active)
        ClearTrack(masked_, last_bounded_.track.a, last_bounded_.track.b, last_bounded_.mover_radius,
                   teb_.config().footprint_radius, config_.mask);
      grid = &masked_;
    }
    // Head-on movers: follow the route shifted to the side kept for the nearest one.
    const auto is_free = [grid](const Eigen::Vector2d& p) {
      if (grid == nullptr) return true;
      const auto cell = grid->geometry.WorldToCell(p.x(), p.y());
      return !cell || !cost::IsLethal(grid->At(*cell));  // beyond the local map: unknown, assumed free
    };
    if (last_bounded_.active) in.global_path = route;
    last_head_on_ = head_on_.Shift(route, movers, is_free);
    if (last_head_on_.side != planning::PassSide::kNone) in.global_path = last_head_on_.route;
  }
  if (grid) in.obstacles = extractor_.Extract(*grid, pose);
  // With time-aware passing the local planner keeps a social margin from movers (head-on, overtaking).
  const double margin = config_.enabled ? config_.decision.social_margin : 0.0;
  for (const planning::Mover& m : movers) {
    // A pacer between walls: while the robot waits for it, it is where it is (its straight-line
    // prediction would walk it through the wall into the lane the robot moves to); once the
    // robot goes, the go check has cleared the run against its to-and-fro walk, which the
    // band's straight-line prediction cannot represent.
    const bool pacer = last_bounded_.active && m.id == last_bounded_.mover_id;
    if (pacer && last_bounded_.go) continue;
    in.obstacles.push_back(planning::TebObstacle{m.position, m.radius + margin, pacer ? Eigen::Vector2d::Zero() : m.velocity});
  }
  in.local_costmap = grid;
  // Holding for a pacer at the hold point: stand and face along the lane, ready to go (a band
  // to a goal under the robot only dithers).
  if (last_bounded_.active && !last_bounded_.go && last_bounded_.wait_s < kHoldReached) {
    last_ = planning::TebPlan{};
    last_.status = planning::TebStatus::kOk;  // no band this cycle
    LocalPlan out;
    const double error = std::remainder(last_bounded_.lane_heading - pose.yaw, 2.0 * M_PI);
    const double w_max = teb_.config().max_vel_theta;
    out.command = Twist2D{0.0, 0.0, std::abs(error) < kHoldHeadingTolerance ? 0.0 : std::clamp(kHoldTurnGain * error, -w_max, w_max)};
    out.status = LocalPlanStatus::kOk;
    return out;
  }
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
    // Crossing a pacer's track: no faster than the go check's run (the turn onto the lane stays).
    const double walk = std::hypot(out.command.vx, out.command.vy);
    if (last_bounded_.go && walk > last_bounded_.speed_limit) {
      const double f = last_bounded_.speed_limit / walk;
      out.command = Twist2D{f * out.command.vx, f * out.command.vy, out.command.wz};
    }
    // Going through a pacer's track, the go check judges the pacer: stop in time's (and the
    // evasion's) straight-line prediction walks a pacer heading for its turn into the lane, and
    // braking would leave the robot standing in its track.
    std::vector<planning::Mover> limiting;
    for (const planning::Mover& m : movers)
      if (!(last_bounded_.go && m.id == last_bounded_.mover_id)) limiting.push_back(m);
    out.command = stop_.Limit(pose, velocity, out.command, limiting).command;
    // Out of the way of a mover that would walk into the robot.
    if (config_.evasion) {
      const planning::TebConfig& t = teb_.config();
      const planning::EvasionLimits limits{t.footprint_radius, t.max_vel_x, t.max_vel_x_backwards, t.max_vel_y,
                                           t.max_vel_theta};
      last_evasion_ = evasion_.Filter(pose, velocity, out.command, limiting, limits,
                                      world.local_costmap ? &walls_ : nullptr, evading_before);
      if (last_evasion_.evading && out.status != LocalPlanStatus::kGoalReached) {
        out.command = last_evasion_.command;
        out.status = LocalPlanStatus::kOk;
      }
    }
  }
  return out;
}

}  // namespace bipednav::nav
