// Fakes for the executive tests: a straight-line global planner, a pure-pursuit local planner,
// a scriptable free-space oracle, and a unicycle "robot" integrated on sim time.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "nav/executive/executive.hpp"

namespace bipednav::nav::testing {

/// Straight line from the start to the goal (0.1 m spacing). `status_for_call(call)` (0-based)
/// can script failures; `detour` bends the line through a point, to change the route.
class FakeGlobalPlanner : public GlobalPlanner {
 public:
  void SetGoal(const Pose2D& goal) override {
    goal_ = goal;
    ++set_goal_calls;
  }
  GlobalPlan Plan(const Pose2D& start, const PlanningInputs& /*world*/) override {
    const int call = calls++;
    last_start = start;
    goal_at_last_plan = goal_;
    GlobalPlan plan;
    plan.status = status_for_call ? status_for_call(call) : PlanStatus::kOk;
    if (plan.status != PlanStatus::kOk) return plan;
    if (use_detour) {
      AppendLine(start, detour, plan.path);
      AppendLine(detour, goal_, plan.path);
    } else {
      AppendLine(start, goal_, plan.path);
    }
    plan.path.push_back(goal_);
    return plan;
  }

  int calls = 0;
  int set_goal_calls = 0;
  Pose2D last_start;
  Pose2D goal_at_last_plan;
  std::function<PlanStatus(int)> status_for_call;
  bool use_detour = false;
  Pose2D detour;

 private:
  static void AppendLine(const Pose2D& a, const Pose2D& b, std::vector<Pose2D>& out) {
    const double length = Distance(a, b);
    const int n = std::max(1, static_cast<int>(std::ceil(length / 0.1)));
    const double yaw = std::atan2(b.y - a.y, b.x - a.x);
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / n;
      out.push_back(Pose2D{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), yaw});
    }
  }
  Pose2D goal_;
};

/// Pure pursuit to a point 0.4 m ahead along the path; stops translating near the goal (the
/// executive owns the final rotation). `infeasible(pose)` scripts kNoFeasibleTrajectory.
class FakeLocalPlanner : public LocalPlanner {
 public:
  LocalPlan Compute(const Pose2D& pose, const Twist2D& /*velocity*/,
                    const std::vector<Pose2D>& path, const Pose2D& goal,
                    const PlanningInputs& /*world*/) override {
    ++calls;
    last_path_size = static_cast<int>(path.size());
    last_goal = goal;
    LocalPlan plan;
    if (infeasible && infeasible(pose)) {
      plan.status = LocalPlanStatus::kNoFeasibleTrajectory;
      return plan;
    }
    if (stall && stall(pose)) {  // a valid but useless command (an elastic band stuck in a corner)
      plan.status = LocalPlanStatus::kOk;
      return plan;
    }
    plan.status = LocalPlanStatus::kOk;
    Pose2D target = path.empty() ? goal : path.back();
    // The first path pose at least 0.4 m away that lies ahead of the robot.
    for (const Pose2D& p : path) {
      const double ahead = std::cos(pose.yaw) * (p.x - pose.x) + std::sin(pose.yaw) * (p.y - pose.y);
      if (Distance(p, pose) >= 0.4 && ahead > 0.0) {
        target = p;
        break;
      }
    }
    const double distance_to_goal = Distance(pose, goal);
    const double heading = AngleDiff(std::atan2(target.y - pose.y, target.x - pose.x), pose.yaw);
    plan.command.wz = std::clamp(2.0 * heading, -0.5, 0.5);
    plan.command.vx = std::abs(heading) > 0.6 ? 0.0 : std::min(0.5, distance_to_goal);
    if (distance_to_goal < 0.05) plan.command = Twist2D{};
    return plan;
  }
  void Reset() override { ++resets; }

  int calls = 0;
  int resets = 0;
  int last_path_size = 0;
  Pose2D last_goal;
  std::function<bool(const Pose2D&)> infeasible;
  std::function<bool(const Pose2D&)> stall;
};

class FakeOracle : public FreeSpaceOracle {
 public:
  bool IsFreeBehind(const Pose2D& pose, double distance, const PlanningInputs& /*world*/) override {
    ++calls;
    last_distance = distance;
    asked.push_back(distance);
    return free_behind ? free_behind(pose) : true;
  }
  bool IsSegmentFree(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                     const PlanningInputs& /*world*/) override {
    ++segment_calls;
    return segment_free ? segment_free(from, to) : true;
  }
  int calls = 0;
  double last_distance = 0.0;
  std::vector<double> asked;  // every distance asked, in order
  std::function<bool(const Pose2D&)> free_behind;
  int segment_calls = 0;
  std::function<bool(const Eigen::Vector2d&, const Eigen::Vector2d&)> segment_free;
};

/// Unicycle robot: integrates the body-frame command exactly as sent (velocity = command).
struct FakeRobot {
  Pose2D pose;
  Twist2D velocity;
  void Step(const Twist2D& command, double dt) {
    velocity = command;
    pose.x += (command.vx * std::cos(pose.yaw) - command.vy * std::sin(pose.yaw)) * dt;
    pose.y += (command.vx * std::sin(pose.yaw) + command.vy * std::cos(pose.yaw)) * dt;
    pose.yaw = NormalizeAngle(pose.yaw + command.wz * dt);
  }
};

/// Bundles the fakes with an executive and a fixed-step loop.
struct Harness {
  explicit Harness(const ExecutiveConfig& config = ExecutiveConfig{}, double step = 0.01)
      : global(std::make_shared<FakeGlobalPlanner>()),
        local(std::make_shared<FakeLocalPlanner>()),
        oracle(std::make_shared<FakeOracle>()),
        executive(Executive::Create(config, global, local, oracle).value()),
        dt(step) {}

  /// One tick at the current time, then the robot moves for dt and time advances.
  ExecutiveOutput Step() {
    ExecutiveOutput out = executive.Tick(now, robot.pose, robot.velocity, PlanningInputs{});
    robot.Step(out.command, dt);
    ++ticks;
    now = ticks * dt;
    return out;
  }
  /// Steps until the executive is terminal/idle or `until` (s) is reached; returns last output.
  ExecutiveOutput RunUntil(double until) {
    ExecutiveOutput out;
    while (now < until - 1e-9) {
      out = Step();
      if (out.state == ExecutiveState::kSucceeded || out.state == ExecutiveState::kFailed ||
          out.state == ExecutiveState::kIdle) {
        break;
      }
    }
    return out;
  }

  std::shared_ptr<FakeGlobalPlanner> global;
  std::shared_ptr<FakeLocalPlanner> local;
  std::shared_ptr<FakeOracle> oracle;
  Executive executive;
  FakeRobot robot;
  double dt;
  long ticks = 0;
  double now = 0.0;
};

}  // namespace bipednav::nav::testing
