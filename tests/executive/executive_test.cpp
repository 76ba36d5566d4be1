// Executive state machine: following to success within tolerance, yaw tolerance and the
// in-place final rotation, preemption, stage rates on sim time, cancel, replan accounting.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/executive/fake_planners.hpp"

namespace bipednav::nav {
namespace {

using testing::Harness;

TEST(ExecutiveFollow, ReachesGoalWithinTolerance) {
  Harness h;
  EXPECT_EQ(h.executive.state(), ExecutiveState::kIdle);
  ASSERT_TRUE(h.executive.SetGoal(Pose2D{3.0, 1.0, 0.3}, 0.2, 0.2));
  EXPECT_EQ(h.global->set_goal_calls, 1);
  const ExecutiveOutput first = h.Step();
  EXPECT_TRUE(first.planner_ran);
  EXPECT_TRUE(first.replanned);
  EXPECT_TRUE(first.controller_ran);  // a path was found: the controller runs at once
  EXPECT_EQ(first.state, ExecutiveState::kFollowing);
  EXPECT_GT(first.command.vx, 0.0);
  const ExecutiveOutput last = h.RunUntil(60.0);
  ASSERT_EQ(last.state, ExecutiveState::kSucceeded) << h.executive.last_reason();
  EXPECT_EQ(last.outcome, Outcome::kSuccess);
  EXPECT_STREQ(ToString(last.outcome), "SUCCESS");
  // The last step applied the zero command, so the robot still has the pose judged at success.
  const Pose2D seen{h.robot.pose.x, h.robot.pose.y, h.robot.pose.yaw};
  EXPECT_LE(Distance(seen, Pose2D{3.0, 1.0, 0.3}), 0.2 + 1e-9);
  EXPECT_LE(std::abs(AngleDiff(seen.yaw, 0.3)), 0.2 + 1e-9);
  EXPECT_EQ(last.command.vx, 0.0);
  EXPECT_EQ(last.command.wz, 0.0);
  EXPECT_EQ(h.executive.counters().goals_succeeded, 1);
  EXPECT_EQ(h.executive.counters().recoveries, 0);
  EXPECT_EQ(h.executive.counters().replans, 0);  // same straight route every time
  EXPECT_GT(h.executive.counters().plans_ok, 10);
  // Terminal: further ticks call nobody and command zero.
  const int planner_calls = h.global->calls;
  const int controller_calls = h.local->calls;
  for (int i = 0; i < 50; ++i) {
    const ExecutiveOutput out = h.Step();
    EXPECT_EQ(out.state, ExecutiveState::kSucceeded);
    EXPECT_EQ(out.command.vx, 0.0);
  }
  EXPECT_EQ(h.global->calls, planner_calls);
  EXPECT_EQ(h.local->calls, controller_calls);
}

TEST(ExecutiveFollow, SucceedsAtOnceWhenAlreadyAtGoal) {
  Harness h;
  h.robot.pose = Pose2D{1.0, 1.0, 0.1};
  h.executive.SetGoal(Pose2D{1.1, 1.0, 0.0});
  const ExecutiveOutput out = h.Step();
  EXPECT_EQ(out.state, ExecutiveState::kSucceeded);
  EXPECT_EQ(h.global->calls, 0);
  ASSERT_EQ(out.events.size(), 2u);  // idle → planning (SetGoal), planning → succeeded
  EXPECT_EQ(out.events[0].to, ExecutiveState::kPlanning);
  EXPECT_EQ(out.events[1].to, ExecutiveState::kSucceeded);
}

TEST(ExecutiveFollow, YawToleranceRespectedWithRotationInPlace) {
  Harness h;
  const Pose2D goal{2.0, 0.0, 1.5};  // arrives heading ~0: must turn ~1.5 rad in place
  h.executive.SetGoal(goal, 0.2, 0.1);
  bool rotated_in_place = false;
  ExecutiveOutput out;
  while (h.now < 60.0) {
    const Pose2D seen = h.robot.pose;
    out = h.Step();
    const bool xy_ok = Distance(seen, goal) <= 0.2;
    const bool yaw_ok = std::abs(AngleDiff(goal.yaw, seen.yaw)) <= 0.1;
    if (out.state == ExecutiveState::kSucceeded) {
      EXPECT_TRUE(xy_ok && yaw_ok);
      break;
    }
    EXPECT_FALSE(xy_ok && yaw_ok) << "within tolerance but not succeeded at t=" << h.now;
    if (xy_ok && out.controller_ran) {
      // Final approach: rotate towards the goal yaw without translating.
      EXPECT_EQ(out.command.vx, 0.0);
      EXPECT_GT(out.command.wz, 0.0);
      rotated_in_place = true;
    }
  }
  EXPECT_EQ(out.state, ExecutiveState::kSucceeded);
  EXPECT_TRUE(rotated_in_place);
}

TEST(ExecutiveFollow, FinalApproachDelegatedToLocalPlannerWhenConfigured) {
  ExecutiveConfig config;
  config.rotate_in_place_at_goal = false;
  Harness h(config);
  // The fake local planner never turns to the goal yaw, so the goal cannot be reached.
  h.executive.SetGoal(Pose2D{1.0, 0.0, 1.5}, 0.2, 0.2);
  h.RunUntil(15.0);
  EXPECT_EQ(h.executive.state(), ExecutiveState::kFollowing);
  EXPECT_LE(Distance(h.robot.pose, Pose2D{1.0, 0.0, 0.0}), 0.2);
  const int calls = h.local->calls;
  h.RunUntil(16.0);
  EXPECT_GE(h.local->calls, calls + 9);  // still asked at 10 Hz at the goal
}

// A local planner that stalls within 0.35 m of the goal (valid zero commands forever): the
// executive's straight approach takes over where the line to the goal is free, and reaches
// the goal; where the oracle says the line is blocked it leaves the local planner in charge.
TEST(ExecutiveFollow, StraightApproachTakesOverFromAStalledLocalPlanner) {
  const Pose2D goal{3.0, 1.0, 0.3};
  for (const bool free : {true, false}) {
    Harness h;
    h.local->stall = [&](const Pose2D& p) { return Distance(p, goal) < 0.35; };
    h.oracle->segment_free = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
      // Asked for the line from the robot to 5 cm past the goal, straight through it.
      const Eigen::Vector2d g(goal.x, goal.y);
      EXPECT_NEAR((to - g).norm(), 0.05, 1e-9);
      EXPECT_NEAR((to - from).norm(), (g - from).norm() + 0.05, 1e-9);
      return free;
    };
    ASSERT_TRUE(h.executive.SetGoal(goal, 0.2, 0.2));
    const ExecutiveOutput last = h.RunUntil(40.0);
    if (free) {
      ASSERT_EQ(last.state, ExecutiveState::kSucceeded) << h.executive.last_reason();
      EXPECT_LE(Distance(h.robot.pose, goal), 0.2 + 1e-9);
    } else {
      EXPECT_NE(last.state, ExecutiveState::kSucceeded) << "drove through a blocked line";
      EXPECT_GT(Distance(h.robot.pose, goal), 0.2);
    }
  }
  ExecutiveConfig off;
  off.approach_distance = 0.0;
  Harness h(off);
  h.local->stall = [&](const Pose2D& p) { return Distance(p, goal) < 0.35; };
  ASSERT_TRUE(h.executive.SetGoal(goal, 0.2, 0.2));
  EXPECT_NE(h.RunUntil(40.0).state, ExecutiveState::kSucceeded);
  EXPECT_EQ(h.oracle->segment_calls, 0);
}

TEST(ExecutivePreemption, NewGoalIsPlannedAtOnce) {
  Harness h;
  h.executive.SetGoal(Pose2D{5.0, 0.0, 0.0});
  h.RunUntil(3.0);
  ASSERT_EQ(h.executive.state(), ExecutiveState::kFollowing);
  // Let one planner tick pass so the periodic schedule is not due on the next tick.
  while (!h.Step().planner_ran) {
  }
  const ExecutiveOutput just_after = h.Step();
  ASSERT_FALSE(just_after.planner_ran);
  const int calls_before = h.global->calls;
  const Pose2D new_goal{0.0, 3.0, 1.57};
  ASSERT_TRUE(h.executive.SetGoal(new_goal));
  EXPECT_EQ(h.executive.state(), ExecutiveState::kPlanning);
  EXPECT_EQ(h.local->resets, 2);
  const Pose2D pose_at_preemption = h.robot.pose;
  const ExecutiveOutput out = h.Step();
  EXPECT_TRUE(out.planner_ran);
  EXPECT_TRUE(out.controller_ran);
  EXPECT_EQ(h.global->calls, calls_before + 1);
  EXPECT_EQ(h.global->goal_at_last_plan.x, new_goal.x);
  EXPECT_EQ(h.global->goal_at_last_plan.y, new_goal.y);
  EXPECT_EQ(h.global->last_start.x, pose_at_preemption.x);
  EXPECT_EQ(out.state, ExecutiveState::kFollowing);
  EXPECT_EQ(h.local->last_goal.y, new_goal.y);
  ASSERT_FALSE(h.executive.path().empty());
  EXPECT_EQ(h.executive.path().back().y, new_goal.y);
  ASSERT_FALSE(out.events.empty());
  EXPECT_NE(out.events.front().reason.find("preempted"), std::string::npos);
  EXPECT_EQ(h.executive.counters().preemptions, 1);
  const ExecutiveOutput last = h.RunUntil(60.0);
  EXPECT_EQ(last.state, ExecutiveState::kSucceeded);
  EXPECT_LE(Distance(h.robot.pose, new_goal), 0.21);
  EXPECT_EQ(h.executive.counters().replans, 0);  // a new goal's first plan is not a replan
}

TEST(ExecutiveRates, PlannerAtFiveHzControllerAtTenHzOnSimTime) {
  for (double dt : {0.01, 0.03, 0.007}) {
    Harness h(ExecutiveConfig{}, dt);
    h.executive.SetGoal(Pose2D{50.0, 0.0, 0.0});  // far: stays following for the whole window
    h.Step();
    const int planner0 = h.global->calls;
    const int controller0 = h.local->calls;
    Twist2D held;
    bool have_held = false;
    while (h.now < 10.0 + 0.5 * dt) {
      const ExecutiveOutput out = h.Step();
      ASSERT_EQ(out.state, ExecutiveState::kFollowing);
      if (out.controller_ran) {
        held = out.command;
        have_held = true;
      } else if (have_held) {
        EXPECT_EQ(out.command.vx, held.vx);  // held between controller ticks
        EXPECT_EQ(out.command.wz, held.wz);
      }
    }
    const double elapsed = h.now - dt;  // time of the first tick counted was ~dt
    EXPECT_NEAR(h.global->calls - planner0, 5.0 * elapsed, 1.5) << "dt=" << dt;
    EXPECT_NEAR(h.local->calls - controller0, 10.0 * elapsed, 1.5) << "dt=" << dt;
  }
}

TEST(ExecutiveRates, ConfigurableFrequencies) {
  ExecutiveConfig config;
  config.planner_frequency = 2.0;
  config.controller_frequency = 20.0;
  Harness h(config);
  h.executive.SetGoal(Pose2D{50.0, 0.0, 0.0});
  h.RunUntil(10.0);
  EXPECT_NEAR(h.global->calls, 20, 1);
  EXPECT_NEAR(h.local->calls, 200, 1);
}

TEST(ExecutiveCancel, CancelStopsAndReportsCanceled) {
  Harness h;
  h.executive.SetGoal(Pose2D{5.0, 0.0, 0.0});
  h.RunUntil(2.0);
  h.executive.Cancel();
  const int planner_calls = h.global->calls;
  const ExecutiveOutput out = h.Step();
  EXPECT_EQ(out.state, ExecutiveState::kIdle);
  EXPECT_EQ(out.outcome, Outcome::kCanceled);
  EXPECT_EQ(out.command.vx, 0.0);
  EXPECT_EQ(h.global->calls, planner_calls);
  // A new goal after cancel runs normally.
  h.executive.SetGoal(Pose2D{2.5, 0.0, 0.0});
  EXPECT_EQ(h.RunUntil(30.0).state, ExecutiveState::kSucceeded);
  EXPECT_EQ(h.executive.counters().preemptions, 0);
}

TEST(ExecutiveReplans, RouteChangeCountsAsReplan) {
  Harness h;
  h.executive.SetGoal(Pose2D{6.0, 0.0, 0.0});
  h.RunUntil(2.0);
  EXPECT_EQ(h.executive.counters().replans, 0);
  h.global->use_detour = true;  // an obstacle discovered: the route bends through (4, 1.5)
  h.global->detour = Pose2D{4.0, 1.5, 0.0};
  bool seen = false;
  while (h.now < 3.0) {
    const ExecutiveOutput out = h.Step();
    if (out.route_changed) {
      EXPECT_TRUE(out.replanned);
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
  EXPECT_EQ(h.executive.counters().replans, 1);  // later plans follow the same detour
}

TEST(ExecutiveGoal, InvalidGoalFails) {
  Harness h;
  EXPECT_FALSE(h.executive.SetGoal(Pose2D{NAN, 0.0, 0.0}));
  EXPECT_EQ(h.executive.state(), ExecutiveState::kFailed);
  EXPECT_EQ(h.executive.outcome(), Outcome::kInvalidGoal);
  EXPECT_FALSE(h.executive.SetGoal(Pose2D{1.0, 0.0, 0.0}, 0.0, 0.2));
  EXPECT_FALSE(h.executive.SetGoal(Pose2D{1.0, 0.0, 0.0}, 0.2, -1.0));
  EXPECT_EQ(h.Step().outcome, Outcome::kInvalidGoal);
  EXPECT_EQ(h.global->calls, 0);
}

TEST(ExecutiveDeterminism, SameInputsSameOutputs) {
  auto run = [] {
    Harness h;
    h.local->infeasible = [](const Pose2D& p) { return p.x > 1.0 && p.x < 1.2; };
    h.executive.SetGoal(Pose2D{3.0, 0.5, 1.0});
    std::vector<double> trace;
    while (h.now < 40.0) {
      const ExecutiveOutput out = h.Step();
      trace.push_back(out.command.vx);
      trace.push_back(out.command.wz);
      if (out.state == ExecutiveState::kSucceeded || out.state == ExecutiveState::kFailed) break;
    }
    return trace;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace bipednav::nav
