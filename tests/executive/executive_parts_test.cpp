// Executive building blocks: RateGate scheduling, route deviation against analytic distances,
// config validation, factory errors and ToString names.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "nav/executive/route_change.hpp"
#include "tests/executive/fake_planners.hpp"

namespace bipednav::nav {
namespace {

TEST(ExecutiveRateGate, RunsAtExactAverageRate) {
  RateGate gate(10.0);
  int runs = 0;
  for (int i = 0; i < 3000; ++i) runs += gate.Due(i * 0.003) ? 1 : 0;  // 9 s of 3 ms ticks
  EXPECT_NEAR(runs, 90, 1);
}

TEST(ExecutiveRateGate, ForceAndRelock) {
  RateGate gate(5.0);
  EXPECT_TRUE(gate.Due(0.0));
  EXPECT_FALSE(gate.Due(0.1));
  gate.Force();
  EXPECT_TRUE(gate.Due(0.1));
  EXPECT_FALSE(gate.Due(0.25));
  EXPECT_TRUE(gate.Due(0.3));
  EXPECT_TRUE(gate.Due(2.0));   // long gap: runs once and re-locks to now
  EXPECT_FALSE(gate.Due(2.1));
  EXPECT_TRUE(gate.Due(2.2));
}

TEST(ExecutiveRouteChange, DeviationMatchesAnalyticDistance) {
  const std::vector<Pose2D> line{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}};
  EXPECT_DOUBLE_EQ(MaxDeviationFromPolyline({{1, 0.5, 0}}, line), 0.5);
  EXPECT_DOUBLE_EQ(MaxDeviationFromPolyline({{3, 1, 0}}, line), 1.0);          // to 2nd segment
  EXPECT_DOUBLE_EQ(MaxDeviationFromPolyline({{-3, 4, 0}}, line), 5.0);         // to the start
  EXPECT_DOUBLE_EQ(MaxDeviationFromPolyline({{1, 0, 0}, {1, -2, 0}}, line), 2.0);
  EXPECT_DOUBLE_EQ(MaxDeviationFromPolyline({}, line), 0.0);
  EXPECT_TRUE(std::isinf(MaxDeviationFromPolyline({{1, 0, 0}}, {})));
  EXPECT_DOUBLE_EQ(MaxDeviationFromPolyline({{1, 1, 0}}, {{0, 0, 0}}), std::sqrt(2.0));
}

TEST(ExecutiveConfig, DefaultsAreValidAndMatchTheBrief) {
  const ExecutiveConfig c;
  EXPECT_TRUE(Validate(c).ok());
  EXPECT_DOUBLE_EQ(c.planner_frequency, 5.0);
  EXPECT_DOUBLE_EQ(c.controller_frequency, 10.0);
  EXPECT_DOUBLE_EQ(c.xy_goal_tolerance, 0.2);
  EXPECT_DOUBLE_EQ(c.yaw_goal_tolerance, 0.2);
  EXPECT_DOUBLE_EQ(c.recovery_backoff_speed, 0.1);
}

TEST(ExecutiveConfig, RejectsBadValues) {
  auto bad = [](auto mutate, const std::string& field) {
    ExecutiveConfig c;
    mutate(c);
    const Result<void> valid = Validate(c);
    ASSERT_FALSE(valid.ok()) << field;
    EXPECT_NE(valid.error().find(field), std::string::npos) << valid.error();
    auto created = Executive::Create(c, std::make_shared<testing::FakeGlobalPlanner>(),
                                     std::make_shared<testing::FakeLocalPlanner>(),
                                     std::make_shared<testing::FakeOracle>());
    EXPECT_FALSE(created.ok());
  };
  bad([](ExecutiveConfig& c) { c.planner_frequency = 0.0; }, "planner_frequency");
  bad([](ExecutiveConfig& c) { c.controller_frequency = NAN; }, "controller_frequency");
  bad([](ExecutiveConfig& c) { c.planner_patience = -1.0; }, "planner_patience");
  bad([](ExecutiveConfig& c) { c.controller_patience = 0.0; }, "controller_patience");
  bad([](ExecutiveConfig& c) { c.xy_goal_tolerance = 0.0; }, "xy_goal_tolerance");
  bad([](ExecutiveConfig& c) { c.recovery_backoff_speed = 0.0; }, "recovery_backoff_speed");
  bad([](ExecutiveConfig& c) { c.min_rotate_vel = c.max_vel_theta + 0.5; }, "min_rotate_vel");
  bad([](ExecutiveConfig& c) { c.recovery_stop_duration = -0.1; }, "recovery_stop_duration");
}

TEST(ExecutiveConfig, FactoryRejectsNullPlugins) {
  const ExecutiveConfig c;
  auto g = std::make_shared<testing::FakeGlobalPlanner>();
  auto l = std::make_shared<testing::FakeLocalPlanner>();
  auto o = std::make_shared<testing::FakeOracle>();
  EXPECT_TRUE(Executive::Create(c, g, l, o).ok());
  EXPECT_FALSE(Executive::Create(c, nullptr, l, o).ok());
  EXPECT_FALSE(Executive::Create(c, g, nullptr, o).ok());
  EXPECT_FALSE(Executive::Create(c, g, l, nullptr).ok());
}

TEST(ExecutiveTypes, OutcomeNamesAreDistinctMbfStyle) {
  std::set<std::string> names;
  for (Outcome o : {Outcome::kNone, Outcome::kSuccess, Outcome::kCanceled, Outcome::kInvalidGoal,
                    Outcome::kNoPathFound, Outcome::kBlockedStart, Outcome::kBlockedGoal,
                    Outcome::kStartOutsideMap, Outcome::kGoalOutsideMap, Outcome::kNotInitialized,
                    Outcome::kNoValidCmd}) {
    const std::string name = ToString(o);
    EXPECT_NE(name, "UNKNOWN");
    for (char ch : name) EXPECT_TRUE((ch >= 'A' && ch <= 'Z') || ch == '_') << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 11u);
  EXPECT_STREQ(ToString(ExecutiveState::kRecovering), "recovering");
  EXPECT_STREQ(ToString(RecoveryPhase::kBackingOff), "backing_off");
  EXPECT_STREQ(ToString(PlanStatus::kGoalBlocked), "goal_blocked");
  EXPECT_STREQ(ToString(LocalPlanStatus::kNoFeasibleTrajectory), "no_feasible_trajectory");
}

}  // namespace
}  // namespace bipednav::nav
