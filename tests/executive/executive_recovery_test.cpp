// Executive recovery and patience: stop → back off while free behind → replan → go on; never
// back off into unknown/occupied space; controller and planner patience give the right outcome.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "tests/executive/fake_planners.hpp"

namespace bipednav::nav {
namespace {

using testing::Harness;

// Blocks the local planner from the first time the robot passes x = 1.5 until `duration`
// seconds later (a pedestrian standing in the way), like the paper's sim-2 experiment.
struct Blockage {
  double start = -1.0;
  double duration = 0.0;
  const double* now = nullptr;
  bool Active(const Pose2D& pose) {
    if (start < 0.0 && pose.x >= 1.5) start = *now;
    return start >= 0.0 && *now < start + duration;
  }
};

TEST(ExecutiveRecovery, StopsBacksOffReplansAndGoesOn) {
  Harness h;
  Blockage block{-1.0, 7.0, &h.now};
  h.local->infeasible = [&block](const Pose2D& p) { return block.Active(p); };
  h.executive.SetGoal(Pose2D{4.0, 0.0, 0.0});
  double recovery_start = -1.0, backoff_start = -1.0, replan_phase_start = -1.0;
  double min_x_during_recovery = 1e9, x_at_block = 0.0;
  bool replanned_in_replanning_phase = false;
  ExecutiveOutput out;
  while (h.now < 60.0) {
    const double t = h.now;
    const Pose2D seen = h.robot.pose;
    out = h.Step();
    if (out.state == ExecutiveState::kRecovering) {
      if (recovery_start < 0.0) {
        recovery_start = t;
        x_at_block = seen.x;
      }
      min_x_during_recovery = std::min(min_x_during_recovery, seen.x);
      if (out.recovery_phase == RecoveryPhase::kStopping) {
        EXPECT_EQ(out.command.vx, 0.0);
        EXPECT_EQ(out.command.wz, 0.0);
      }
      if (out.recovery_phase == RecoveryPhase::kBackingOff) {
        if (backoff_start < 0.0) backoff_start = t;
        EXPECT_DOUBLE_EQ(out.command.vx, -0.1);  // recovery_backoff_speed
        EXPECT_EQ(out.command.wz, 0.0);
      }
      if (out.recovery_phase == RecoveryPhase::kReplanning) {
        if (replan_phase_start < 0.0) replan_phase_start = t;
        EXPECT_EQ(out.command.vx, 0.0);
        if (out.planner_ran && t - replan_phase_start < 0.015) replanned_in_replanning_phase = true;
      }
    } else {
      EXPECT_GE(out.command.vx, 0.0) << "backwards outside recovery at t=" << t;
    }
    if (out.state == ExecutiveState::kSucceeded) break;
  }
  ASSERT_EQ(out.state, ExecutiveState::kSucceeded) << h.executive.last_reason();
  ASSERT_GE(recovery_start, 0.0);
  EXPECT_NEAR(backoff_start - recovery_start, 0.5, 0.011);  // recovery_stop_duration
  // Backed off the maximum 0.5 m (the blockage lasts longer than the 5 s back-off).
  EXPECT_NEAR(x_at_block - min_x_during_recovery, 0.5, 0.02);
  ASSERT_GE(replan_phase_start, 0.0);
  EXPECT_TRUE(replanned_in_replanning_phase);  // forced plan right after the back-off
  EXPECT_EQ(h.executive.counters().recoveries, 1);
  EXPECT_GT(h.oracle->calls, 0);
  // The back-off asked for recovery_backoff_check_distance, and only that.
  for (double d : h.oracle->asked) EXPECT_DOUBLE_EQ(d, 0.3);
}

TEST(ExecutiveRecovery, ShortBlockageEndsDuringBackOff) {
  Harness h;
  Blockage block{-1.0, 2.0, &h.now};
  h.local->infeasible = [&block](const Pose2D& p) { return block.Active(p); };
  h.executive.SetGoal(Pose2D{4.0, 0.0, 0.0});
  bool backed_off = false;
  bool replanning_phase = false;
  ExecutiveOutput out;
  while (h.now < 60.0) {
    out = h.Step();
    backed_off |= out.command.vx < 0.0;
    replanning_phase |= out.recovery_phase == RecoveryPhase::kReplanning;
    if (out.state == ExecutiveState::kSucceeded) break;
  }
  EXPECT_EQ(out.state, ExecutiveState::kSucceeded);
  EXPECT_TRUE(backed_off);
  EXPECT_FALSE(replanning_phase);  // a valid command during the back-off ended the recovery
  EXPECT_EQ(h.executive.counters().recoveries, 1);
}

TEST(ExecutiveRecovery, NeverBacksOffWhenNotFreeBehind) {
  Harness h;
  Blockage block{-1.0, 3.0, &h.now};
  h.local->infeasible = [&block](const Pose2D& p) { return block.Active(p); };
  h.oracle->free_behind = [](const Pose2D&) { return false; };
  h.executive.SetGoal(Pose2D{4.0, 0.0, 0.0});
  bool saw_replanning = false;
  ExecutiveOutput out;
  while (h.now < 60.0) {
    out = h.Step();
    EXPECT_GE(out.command.vx, 0.0) << "backed off into unknown space at t=" << h.now;
    saw_replanning |= out.recovery_phase == RecoveryPhase::kReplanning;
    if (out.state == ExecutiveState::kSucceeded) break;
  }
  EXPECT_TRUE(saw_replanning);
  EXPECT_EQ(out.state, ExecutiveState::kSucceeded);
  EXPECT_EQ(h.executive.counters().recoveries, 1);
}

TEST(ExecutiveRecovery, BackOffStopsWhereFreeSpaceEnds) {
  Harness h;
  Blockage block{-1.0, 8.0, &h.now};
  h.local->infeasible = [&block](const Pose2D& p) { return block.Active(p); };
  // Known-free space behind the robot only down to x = 1.0 (check distance 0.3 m: x - 0.3).
  h.oracle->free_behind = [](const Pose2D& p) { return p.x - 0.3 * std::cos(p.yaw) >= 1.0; };
  h.executive.SetGoal(Pose2D{4.0, 0.0, 0.0});
  double min_x = 1e9;
  ExecutiveOutput out;
  while (h.now < 60.0) {
    out = h.Step();
    if (out.state == ExecutiveState::kRecovering) min_x = std::min(min_x, h.robot.pose.x);
    if (out.state == ExecutiveState::kSucceeded) break;
  }
  EXPECT_EQ(out.state, ExecutiveState::kSucceeded);
  // Blocked at x ≈ 1.5-1.55; backed off until x - 0.3 < 1.0, i.e. to x ≈ 1.3 (within one
  // 0.001 m step), not the full 0.5 m.
  EXPECT_NEAR(min_x, 1.3, 0.002);
}

TEST(ExecutiveRecovery, PathBlockedInGlobalPlannerTriggersRecovery) {
  Harness h;
  // Global planner finds no path on calls 10..19 (2 s at 5 Hz), then the way is clear again.
  h.global->status_for_call = [](int call) {
    return call >= 10 && call < 20 ? PlanStatus::kNoPath : PlanStatus::kOk;
  };
  h.executive.SetGoal(Pose2D{4.0, 0.0, 0.0});
  bool recovering = false;
  ExecutiveOutput out;
  while (h.now < 60.0) {
    out = h.Step();
    if (out.state == ExecutiveState::kRecovering) {
      recovering = true;
      EXPECT_FALSE(h.executive.path_valid() && out.recovery_phase == RecoveryPhase::kStopping &&
                   out.command.vx > 0.0);
    }
    if (!h.executive.path_valid()) {
      EXPECT_LE(out.command.vx, 0.0);  // never drive on a bad path
    }
    if (out.state == ExecutiveState::kSucceeded) break;
  }
  EXPECT_TRUE(recovering);
  EXPECT_EQ(out.state, ExecutiveState::kSucceeded);
  EXPECT_EQ(h.executive.counters().recoveries, 1);
}

TEST(ExecutivePatience, ControllerPatienceExceededFailsWithNoValidCmd) {
  ExecutiveConfig config;
  config.controller_patience = 3.0;
  Harness h(config);
  Blockage block{-1.0, 1e9, &h.now};  // blocked for good
  h.local->infeasible = [&block](const Pose2D& p) { return block.Active(p); };
  h.executive.SetGoal(Pose2D{4.0, 0.0, 0.0});
  const ExecutiveOutput out = h.RunUntil(60.0);
  ASSERT_EQ(out.state, ExecutiveState::kFailed);
  EXPECT_EQ(out.outcome, Outcome::kNoValidCmd);
  EXPECT_STREQ(ToString(out.outcome), "NO_VALID_CMD");
  EXPECT_EQ(out.command.vx, 0.0);
  // The last valid command was at most one controller period before the blockage started.
  const double failed_at = h.now - h.dt;
  EXPECT_GT(failed_at - block.start, 3.0 - 0.1 - 1e-9);
  EXPECT_LT(failed_at - block.start, 3.0 + 0.1 + 1e-9);
  EXPECT_EQ(h.executive.counters().recoveries, 1);
  ASSERT_FALSE(out.events.empty());
  EXPECT_NE(out.events.back().reason.find("controller patience"), std::string::npos);
}

TEST(ExecutivePatience, NoRecoveryLeftStopsAndWaitsForPatience) {
  ExecutiveConfig config;
  config.recovery_enabled = false;
  config.controller_patience = 2.0;
  Harness h(config);
  Blockage block{-1.0, 1e9, &h.now};
  h.local->infeasible = [&block](const Pose2D& p) { return block.Active(p); };
  h.executive.SetGoal(Pose2D{4.0, 0.0, 0.0});
  ExecutiveOutput out;
  while (h.now < 60.0) {
    out = h.Step();
    EXPECT_NE(out.state, ExecutiveState::kRecovering);
    EXPECT_GE(out.command.vx, 0.0);
    if (block.start >= 0.0 && h.now > block.start + 0.2 && out.state == ExecutiveState::kFollowing) {
      EXPECT_EQ(out.command.vx, 0.0);  // stopped
    }
    if (out.state == ExecutiveState::kFailed) break;
  }
  EXPECT_EQ(out.outcome, Outcome::kNoValidCmd);
  EXPECT_EQ(h.executive.counters().recoveries, 0);
}

TEST(ExecutivePatience, UnreachableGoalFailsWithNoPathAfterPlannerPatience) {
  ExecutiveConfig config;
  config.planner_patience = 4.0;
  Harness h(config);
  h.global->status_for_call = [](int) { return PlanStatus::kNoPath; };
  h.executive.SetGoal(Pose2D{4.0, 0.0, 0.0});
  ExecutiveOutput out;
  while (h.now < 60.0) {
    out = h.Step();
    if (out.state == ExecutiveState::kFailed) break;
    EXPECT_EQ(out.state, ExecutiveState::kPlanning);
    EXPECT_EQ(out.command.vx, 0.0);
  }
  ASSERT_EQ(out.state, ExecutiveState::kFailed);
  EXPECT_EQ(out.outcome, Outcome::kNoPathFound);
  const double failed_at = h.now - h.dt;
  EXPECT_GT(failed_at, 4.0);
  EXPECT_LE(failed_at, 4.0 + 0.2 + 1e-9);  // first planner tick after the patience
  EXPECT_NEAR(h.global->calls, 4.0 * 5.0 + 1, 1);
  EXPECT_EQ(h.local->calls, 0);
}

// Every failing planner status reaches its own outcome (none folded into another).
TEST(ExecutivePatience, EachPlannerStatusHasItsOutcome) {
  for (auto [status, outcome] :
       {std::pair{PlanStatus::kNoPath, Outcome::kNoPathFound},
        std::pair{PlanStatus::kStartBlocked, Outcome::kBlockedStart},
        std::pair{PlanStatus::kGoalBlocked, Outcome::kBlockedGoal},
        std::pair{PlanStatus::kStartOutsideMap, Outcome::kStartOutsideMap},
        std::pair{PlanStatus::kGoalOutsideMap, Outcome::kGoalOutsideMap},
        std::pair{PlanStatus::kNoMap, Outcome::kNotInitialized},
        std::pair{PlanStatus::kNoGoal, Outcome::kNotInitialized},
        std::pair{PlanStatus::kNoStart, Outcome::kNotInitialized}}) {
    Harness h;
    h.global->status_for_call = [status = status](int) { return status; };
    h.executive.SetGoal(Pose2D{4.0, 0.0, 0.0});
    EXPECT_EQ(h.RunUntil(60.0).outcome, outcome);
  }
}

TEST(ExecutivePatience, PatienceRestartsWithEachGoal) {
  ExecutiveConfig config;
  config.planner_patience = 3.0;
  Harness h(config);
  h.global->status_for_call = [](int) { return PlanStatus::kNoPath; };
  h.executive.SetGoal(Pose2D{4.0, 0.0, 0.0});
  h.RunUntil(2.5);
  h.executive.SetGoal(Pose2D{0.0, 4.0, 0.0});  // preempt before the patience runs out
  const double t0 = h.now;
  const ExecutiveOutput out = h.RunUntil(60.0);
  EXPECT_EQ(out.outcome, Outcome::kNoPathFound);
  EXPECT_GT(h.now - t0, 3.0);
}

}  // namespace
}  // namespace bipednav::nav
