#include "nav/executive/executive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "nav/executive/route_change.hpp"

namespace bipednav::nav {
namespace {

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

std::string FmtPose(const Pose2D& p) {
  return "(" + Fmt(p.x) + ", " + Fmt(p.y) + ", " + Fmt(p.yaw) + ")";
}

bool Finite(const Twist2D& t) {
  return std::isfinite(t.vx) && std::isfinite(t.vy) && std::isfinite(t.wz);
}

Outcome PlannerFailureOutcome(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
    case PlanStatus::kNoPath: return Outcome::kNoPathFound;
    case PlanStatus::kStartBlocked: return Outcome::kBlockedStart;
    case PlanStatus::kGoalBlocked: return Outcome::kBlockedGoal;
    case PlanStatus::kStartOutsideMap: return Outcome::kStartOutsideMap;
    case PlanStatus::kGoalOutsideMap: return Outcome::kGoalOutsideMap;
    case PlanStatus::kNoGoal:
    case PlanStatus::kNoStart:
    case PlanStatus::kNoMap: return Outcome::kNotInitialized;
  }
  return Outcome::kNoPathFound;
}

}  // namespace

Result<Executive> Executive::Create(const ExecutiveConfig& config,
                                    std::shared_ptr<GlobalPlanner> global_planner,
                                    std::shared_ptr<LocalPlanner> local_planner,
                                    std::shared_ptr<FreeSpaceOracle> free_space) {
  if (Result<void> valid = Validate(config); !valid) return MakeError(valid.error());
  if (!global_planner) return MakeError("Executive: global planner is null");
  if (!local_planner) return MakeError("Executive: local planner is null");
  if (!free_space) return MakeError("Executive: free-space oracle is null");
  return Executive(config, std::move(global_planner), std::move(local_planner),
                   std::move(free_space));
}

Executive::Executive(const ExecutiveConfig& config, std::shared_ptr<GlobalPlanner> global_planner,
                     std::shared_ptr<LocalPlanner> local_planner,
                     std::shared_ptr<FreeSpaceOracle> oracle)
    : config_(config),
      global_(std::move(global_planner)),
      local_(std::move(local_planner)),
      oracle_(std::move(oracle)),
      planner_gate_(config.planner_frequency),
      controller_gate_(config.controller_frequency) {
  goal_.xy_tolerance = config.xy_goal_tolerance;
  goal_.yaw_tolerance = config.yaw_goal_tolerance;
}

bool Executive::Active() const {
  return state_ == ExecutiveState::kPlanning || state_ == ExecutiveState::kFollowing ||
         state_ == ExecutiveState::kRecovering;
}

void Executive::Transition(ExecutiveState to, std::string reason) {
  pending_events_.push_back(ExecutiveEvent{now_, state_, to, reason});
  state_ = to;
  last_reason_ = std::move(reason);
}

void Executive::Finish(ExecutiveState to, Outcome outcome, std::string reason) {
  Transition(to, std::move(reason));
  outcome_ = outcome;
  phase_ = RecoveryPhase::kNone;
  held_command_ = Twist2D{};
}

void Executive::SetPhase(RecoveryPhase phase, double now, const std::string& reason) {
  phase_ = phase;
  phase_start_time_ = now;
  pending_events_.push_back(ExecutiveEvent{now_, state_, state_,
                                           std::string("recovery ") + ToString(phase) + ": " +
                                               reason});
  last_reason_ = pending_events_.back().reason;
}

bool Executive::SetGoal(const Pose2D& goal, double xy_tolerance, double yaw_tolerance) {
  const bool was_active = Active();
  if (was_active) ++counters_.preemptions;
  goal_ = ExecutiveGoal{goal, xy_tolerance, yaw_tolerance};
  path_.clear();
  path_valid_ = false;
  first_plan_of_goal_ = true;
  goal_started_ = false;
  goal_recoveries_ = 0;
  outcome_ = Outcome::kNone;
  phase_ = RecoveryPhase::kNone;
  const bool valid = std::isfinite(goal.x) && std::isfinite(goal.y) && std::isfinite(goal.yaw) &&
                     std::isfinite(xy_tolerance) && xy_tolerance > 0.0 &&
                     std::isfinite(yaw_tolerance) && yaw_tolerance > 0.0;
  if (!valid) {
    Finish(ExecutiveState::kFailed, Outcome::kInvalidGoal,
           "invalid goal " + FmtPose(goal) + " (tolerances " + Fmt(xy_tolerance) + " m, " +
               Fmt(yaw_tolerance) + " rad)");
    return false;
  }
  global_->SetGoal(goal);
  local_->Reset();
  planner_gate_.Force();
  controller_gate_.Force();
  Transition(ExecutiveState::kPlanning,
             std::string(was_active ? "preempted by new goal " : "new goal ") + FmtPose(goal));
  return true;
}

bool Executive::SetGoal(const Pose2D& goal) {
  return SetGoal(goal, config_.xy_goal_tolerance, config_.yaw_goal_tolerance);
}

void Executive::Cancel() {
  if (!Active()) return;
  Finish(ExecutiveState::kIdle, Outcome::kCanceled, "canceled");
}

ExecutiveOutput Executive::Tick(double now, const Pose2D& pose, const Twist2D& velocity,
                                const PlanningInputs& world) {
  ExecutiveOutput out;
  now_ = now;
  if (Active()) {
    if (!goal_started_) {
      goal_started_ = true;
      last_plan_ok_time_ = now;
      last_cmd_ok_time_ = now;
    }
    const double xy_error = Distance(pose, goal_.pose);
    const double yaw_error = std::abs(AngleDiff(goal_.pose.yaw, pose.yaw));
    if (xy_error <= goal_.xy_tolerance && yaw_error <= goal_.yaw_tolerance) {
      ++counters_.goals_succeeded;
      Finish(ExecutiveState::kSucceeded, Outcome::kSuccess,
             "goal reached: xy error " + Fmt(xy_error) + " m, yaw error " + Fmt(yaw_error) +
                 " rad");
    }
  }
  if (Active() && planner_gate_.Due(now)) RunPlanner(now, pose, world, out);
  if (state_ == ExecutiveState::kPlanning) {
    held_command_ = Twist2D{};
  } else if (state_ == ExecutiveState::kFollowing) {
    RunFollowing(now, pose, velocity, world, out);
  } else if (state_ == ExecutiveState::kRecovering) {
    RunRecovery(now, pose, velocity, world, out);
  }
  if (!Active()) held_command_ = Twist2D{};
  out.command = held_command_;
  out.state = state_;
  out.recovery_phase = phase_;
  out.outcome = outcome_;
  out.events = std::move(pending_events_);
  pending_events_.clear();
  return out;
}

void Executive::RunPlanner(double now, const Pose2D& pose, const PlanningInputs& world, ExecutiveOutput& out) {
  out.planner_ran = true;
  ++counters_.planner_calls;
  GlobalPlan plan = global_->Plan(pose, world);
  if (plan.status == PlanStatus::kOk && !plan.path.empty()) {
    ++counters_.plans_ok;
    if (!first_plan_of_goal_ &&
        MaxDeviationFromPolyline(plan.path, path_) > config_.replan_route_change_distance) {
      ++counters_.replans;
      out.route_changed = true;
    }
    first_plan_of_goal_ = false;
    path_ = std::move(plan.path);
    path_valid_ = true;
    last_plan_ok_time_ = now;
    last_plan_status_ = PlanStatus::kOk;
    out.replanned = true;
    if (state_ == ExecutiveState::kPlanning) {
      Transition(ExecutiveState::kFollowing,
                 "global plan found: " + std::to_string(path_.size()) + " poses");
      last_cmd_ok_time_ = now;
      controller_gate_.Force();
    }
    return;
  }
  const PlanStatus status = plan.status == PlanStatus::kOk ? PlanStatus::kNoPath : plan.status;
  last_plan_status_ = status;
  path_valid_ = false;
  const std::string why = std::string("global planner: ") + ToString(status);
  if (now - last_plan_ok_time_ > config_.planner_patience) {
    Finish(ExecutiveState::kFailed, PlannerFailureOutcome(status),
           "planner patience exceeded (" + Fmt(config_.planner_patience) + " s), " + why);
    return;
  }
  if (state_ == ExecutiveState::kFollowing) StartRecoveryOrStop(now, pose, why);
}

void Executive::StartRecoveryOrStop(double now, const Pose2D& pose, const std::string& why) {
  held_command_ = Twist2D{};
  if (state_ == ExecutiveState::kRecovering) return;
  const bool allowed = config_.recovery_enabled &&
                       (config_.max_recoveries < 0 || goal_recoveries_ < config_.max_recoveries);
  if (!allowed) {
    pending_events_.push_back(
        ExecutiveEvent{now_, state_, state_, "stopped (no recovery left): " + why});
    last_reason_ = pending_events_.back().reason;
    return;
  }
  ++goal_recoveries_;
  ++counters_.recoveries;
  recovery_start_pose_ = pose;
  Transition(ExecutiveState::kRecovering, "recovery started: " + why);
  SetPhase(RecoveryPhase::kStopping, now, why);
}

bool Executive::FinalApproach(const Pose2D& pose, const PlanningInputs& world, Twist2D& command) {
  const double distance = Distance(pose, goal_.pose);
  if (!(config_.approach_distance > 0.0) || distance > config_.approach_distance || distance <= 1e-6) return false;
  // The straight line robot -> goal, and 5 cm beyond it.
  const double bearing = std::atan2(goal_.pose.y - pose.y, goal_.pose.x - pose.x);
  const double beyond = 0.05;
  const Eigen::Vector2d past_goal(goal_.pose.x + beyond * std::cos(bearing), goal_.pose.y + beyond * std::sin(bearing));
  if (!oracle_->IsSegmentFree(Eigen::Vector2d(pose.x, pose.y), past_goal, world)) return false;
  const double error = AngleDiff(bearing, pose.yaw);
  const double wz = std::clamp(config_.rotate_gain * error, -config_.max_vel_theta, config_.max_vel_theta);
  const double vx = std::abs(error) < config_.approach_max_bearing ? std::min(config_.approach_speed, distance) : 0.0;
  command = Twist2D{vx, 0.0, wz};
  return true;
}

bool Executive::ComputeCommand(const Pose2D& pose, const Twist2D& velocity, const PlanningInputs& world,
                               Twist2D& command, ExecutiveOutput& out, std::string& failure) {
  out.controller_ran = true;
  if (config_.rotate_in_place_at_goal && Distance(pose, goal_.pose) <= goal_.xy_tolerance) {
    const double error = AngleDiff(goal_.pose.yaw, pose.yaw);
    double wz = std::clamp(config_.rotate_gain * error, -config_.max_vel_theta,
                           config_.max_vel_theta);
    if (std::abs(wz) < config_.min_rotate_vel) wz = std::copysign(config_.min_rotate_vel, error);
    command = Twist2D{0.0, 0.0, wz};
    return true;
  }
  if (FinalApproach(pose, world, command)) return true;
  ++counters_.controller_calls;
  const LocalPlan plan = local_->Compute(pose, velocity, path_, goal_.pose, world);
  const bool valid = (plan.status == LocalPlanStatus::kOk ||
                      plan.status == LocalPlanStatus::kGoalReached) &&
                     Finite(plan.command);
  if (valid) {
    command = plan.command;
    return true;
  }
  failure = std::string("local planner: ") +
            (Finite(plan.command) ? ToString(plan.status) : "non-finite command");
  return false;
}

void Executive::RunFollowing(double now, const Pose2D& pose, const Twist2D& velocity,
                             const PlanningInputs& world, ExecutiveOutput& out) {
  if (!controller_gate_.Due(now)) return;  // hold the last command between controller ticks
  if (!path_valid_) {
    held_command_ = Twist2D{};
    return;
  }
  Twist2D command;
  std::string failure;
  if (ComputeCommand(pose, velocity, world, command, out, failure)) {
    held_command_ = command;
    last_cmd_ok_time_ = now;
    return;
  }
  held_command_ = Twist2D{};
  if (now - last_cmd_ok_time_ > config_.controller_patience) {
    Finish(ExecutiveState::kFailed, Outcome::kNoValidCmd,
           "controller patience exceeded (" + Fmt(config_.controller_patience) + " s), " +
               failure);
    return;
  }
  StartRecoveryOrStop(now, pose, failure);
}

void Executive::RunRecovery(double now, const Pose2D& pose, const Twist2D& velocity,
                            const PlanningInputs& world, ExecutiveOutput& out) {
  held_command_ = Twist2D{};
  if (phase_ == RecoveryPhase::kStopping) {
    if (now - phase_start_time_ + 1e-9 < config_.recovery_stop_duration) return;
    SetPhase(RecoveryPhase::kBackingOff, now, "stopped");
  }
  // Probe: a valid local command (on a valid path) ends the recovery.
  if (controller_gate_.Due(now) && path_valid_ && phase_ != RecoveryPhase::kStopping) {
    Twist2D command;
    std::string failure;
    if (ComputeCommand(pose, velocity, world, command, out, failure)) {
      phase_ = RecoveryPhase::kNone;
      held_command_ = command;
      last_cmd_ok_time_ = now;
      Transition(ExecutiveState::kFollowing, "recovered: valid command");
      return;
    }
    if (now - last_cmd_ok_time_ > config_.controller_patience) {
      Finish(ExecutiveState::kFailed, Outcome::kNoValidCmd,
             "controller patience exceeded (" + Fmt(config_.controller_patience) +
                 " s) while recovering, " + failure);
      return;
    }
  }
  if (phase_ == RecoveryPhase::kBackingOff) {
    const double travelled = Distance(pose, recovery_start_pose_);
    const double max_time =
        2.0 * config_.recovery_backoff_max_distance / config_.recovery_backoff_speed;
    std::string done;
    if (travelled >= config_.recovery_backoff_max_distance) {
      done = "backed off " + Fmt(travelled) + " m";
    } else if (now - phase_start_time_ > max_time) {
      done = "back-off time limit (" + Fmt(max_time) + " s)";
    } else if (!oracle_->IsFreeBehind(pose, config_.recovery_backoff_check_distance, world)) {
      done = "not free behind";
    }
    if (done.empty()) {
      held_command_ = Twist2D{-config_.recovery_backoff_speed, 0.0, 0.0};
      return;
    }
    SetPhase(RecoveryPhase::kReplanning, now, done);
    planner_gate_.Force();
    controller_gate_.Force();
  }
  // kReplanning: zero command; the forced plan runs next tick, then probes at controller rate.
}

}  // namespace bipednav::nav
