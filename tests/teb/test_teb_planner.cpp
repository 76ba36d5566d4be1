// Behaviour of the TEB planner against independent truth: time-optimal bang-bang profiles,
// analytic clearances, kinematic residuals, bitwise repeatability.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nav/planning/teb/feasibility.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"
#include "nav/planning/teb/teb_optimizer.hpp"
#include "nav/planning/teb/teb_planner.hpp"
#include "nav/planning/teb/term_kinematics_nh.hpp"

namespace bipednav::planning {
namespace {

std::vector<Eigen::Vector2d> StraightPath(Eigen::Vector2d a, Eigen::Vector2d b, double step = 0.1) {
  std::vector<Eigen::Vector2d> p;
  const int n = static_cast<int>(std::ceil((b - a).norm() / step));
  for (int i = 0; i <= n; ++i) p.push_back(a + (b - a) * (static_cast<double>(i) / n));
  return p;
}

Band ToBand(const TebTrajectory& t) {
  std::vector<Pose2D> poses;
  std::vector<double> dts;
  for (std::size_t k = 0; k < t.poses.size(); ++k) {
    poses.push_back(t.poses[k].pose);
    if (k + 1 < t.poses.size()) dts.push_back(t.poses[k + 1].t - t.poses[k].t);
  }
  return Band::FromPoses(poses, dts);
}

TebPlanner MakePlanner(const TebConfig& c) {
  auto p = TebPlanner::Create(c);
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error());
  return std::move(p).value();
}

// Tolerances on the constraints after optimisation (penalties are soft; ε = 0.05 margin inside).
constexpr double kVelTol = 0.03;   // m/s, rad/s beyond the limit
constexpr double kAccTol = 0.08;   // m/s², rad/s² beyond the limit
constexpr double kNhTol = 0.01;    // m, arc-constraint residual per segment
constexpr double kDistTol = 0.02;  // m below min_obstacle_dist

// Checks v, ω and a, α against the limits (with start velocity v0 and rest at the end).
void ExpectWithinLimits(const Band& band, const TebConfig& c, double v0, bool rest_at_end) {
  std::vector<SegmentVelocity> s;
  for (int k = 0; k < band.NumSegments(); ++k) {
    s.push_back(ComputeSegmentVelocity(band, k, DriveModeOf(c), c.sigmoid_gain));
    EXPECT_LE(s[k].vx, c.max_vel_x + kVelTol) << k;
    EXPECT_GE(s[k].vx, -c.max_vel_x_backwards - kVelTol) << k;
    EXPECT_LE(std::abs(s[k].vy), c.max_vel_y + kVelTol) << k;
    EXPECT_LE(std::abs(s[k].w), c.max_vel_theta + kVelTol) << k;
  }
  for (int k = 0; k + 1 < band.NumSegments(); ++k) {
    const double tsum = band.Dt(k) + band.Dt(k + 1);
    EXPECT_LE(std::abs(2.0 * (s[k + 1].vx - s[k].vx) / tsum), c.acc_lim_x + kAccTol) << k;
    EXPECT_LE(std::abs(2.0 * (s[k + 1].w - s[k].w) / tsum), c.acc_lim_theta + kAccTol) << k;
  }
  EXPECT_LE(std::abs((s.front().vx - v0) / band.Dt(0)), c.acc_lim_x + kAccTol);
  if (rest_at_end) {
    EXPECT_LE(std::abs(s.back().vx / band.Dt(band.NumSegments() - 1)), c.acc_lim_x + kAccTol);
  }
}

TEST(TebPlanner, FreeSpaceStraightGoalIsTimeOptimalWithinLimits) {
  TebConfig c;
  TebPlanner planner = MakePlanner(c);
  TebInputs in;
  in.goal = {1.5, 0.0, 0.0};
  in.global_path = StraightPath({0, 0}, {1.5, 0});
  const TebPlan plan = planner.Plan(in);
  ASSERT_EQ(plan.status, TebStatus::kOk);
  ASSERT_EQ(plan.alternatives.size(), 1u);  // no obstacles: one class
  const Band band = ToBand(*plan.Selected());
  ExpectWithinLimits(band, c, 0.0, true);
  for (int k = 0; k < band.NumPoses(); ++k) {
    EXPECT_NEAR(band.Y(k), 0.0, 1e-3);
    EXPECT_NEAR(band.Theta(k), 0.0, 1e-3);
  }
  // Time-optimal means bang-bang: every velocity change happens at (nearly) full acceleration and
  // the rest is cruising at the (ε-tightened) speed limit; at most two transition intervals.
  const double ve = c.max_vel_x - c.penalty_epsilon, ae = c.acc_lim_x - c.penalty_epsilon;
  int transitions = 0;
  for (int k = 0; k + 1 < band.NumSegments(); ++k) {
    const double v0 = ComputeSegmentVelocity(band, k, DriveModeOf(c), c.sigmoid_gain).vx;
    const double v1 = ComputeSegmentVelocity(band, k + 1, DriveModeOf(c), c.sigmoid_gain).vx;
    const double a = 2.0 * (v1 - v0) / (band.Dt(k) + band.Dt(k + 1));
    const bool ramp = std::abs(a) > 0.75 * ae;
    const bool cruise = std::min(v0, v1) > ve - kVelTol;
    if (!ramp && !cruise) ++transitions;
  }
  EXPECT_LE(transitions, 2);
  // Total time vs the continuous trapezoid L/v + v/a: the band's finite differences (average
  // segment velocities, as in teb_local_planner) gain up to one ΔT at each end over it.
  const double L = 1.5;
  const double t_hard = L / c.max_vel_x + c.max_vel_x / c.acc_lim_x;
  const double t_eps = L / ve + ve / ae;
  EXPECT_GT(band.TotalTime(), t_hard - band.Dt(0) - band.Dt(band.NumSegments() - 1));
  EXPECT_LT(band.TotalTime(), 1.10 * t_eps);
  // Starting from rest: the first command is a gentle forward acceleration, no turning.
  EXPECT_GT(plan.command.vx, 0.0);
  EXPECT_LE(plan.command.vx, (c.acc_lim_x + kAccTol) * band.Dt(0));
  EXPECT_NEAR(plan.command.wz, 0.0, 1e-3);
}

// Runs a few cycles from the same state so the warm-started bands converge.
TebPlan PlanCycles(TebPlanner& planner, const TebInputs& in, int cycles) {
  TebPlan plan;
  for (int i = 0; i < cycles; ++i) plan = planner.Plan(in);
  return plan;
}

double MinY(const TebTrajectory& t) {
  double m = 1e9;
  for (const TimedPose& p : t.poses) m = std::min(m, p.pose.y);
  return m;
}
double MaxY(const TebTrajectory& t) {
  double m = -1e9;
  for (const TimedPose& p : t.poses) m = std::max(m, p.pose.y);
  return m;
}

TebInputs ObstacleOnPath() {
  TebInputs in;
  in.goal = {2.0, 0.0, 0.0};
  in.global_path = StraightPath({0, 0}, {2.0, 0});
  in.obstacles.push_back({{1.0, 0.02}, 0.15, {0.0, 0.0}});  // r = 0.15 m cylinder (paper sim 1)
  return in;
}

TEST(TebPlanner, ObstacleOnPathKeepsMinDistanceAndHasLeftAndRightAlternatives) {
  TebConfig c;
  TebPlanner planner = MakePlanner(c);
  const TebInputs in = ObstacleOnPath();
  const TebPlan plan = PlanCycles(planner, in, 5);
  ASSERT_EQ(plan.status, TebStatus::kOk);
  int left = 0, right = 0;
  for (const TebTrajectory& t : plan.alternatives) {
    const Band band = ToBand(t);
    // Clearance to the cylinder surface along the whole band (segments sampled every 1 cm).
    EXPECT_GE(BandClearance(band, in.obstacles, 0.01), c.min_obstacle_dist - kDistTol);
    EXPECT_TRUE(t.feasible);
    if (MinY(t) > -0.02 && MaxY(t) > 0.3) ++left;
    if (MaxY(t) < 0.02 && MinY(t) < -0.3) ++right;
  }
  EXPECT_EQ(left, 1);
  EXPECT_EQ(right, 1);
  // The two classes differ by one full turn around the obstacle (winding ±π).
  ASSERT_GE(plan.alternatives.size(), 2u);
  ASSERT_EQ(plan.alternatives[0].signature.size(), 1u);
  EXPECT_NEAR(std::abs(plan.alternatives[0].signature[0] - plan.alternatives[1].signature[0]),
              2.0 * M_PI, 0.6);
  // The obstacle sits slightly left of the path: passing right is shorter and is selected.
  EXPECT_LT(MaxY(*plan.Selected()), 0.02);
}

TEST(TebPlanner, AllConstraintsHoldAfterOptimisation) {
  TebConfig c;
  TebPlanner planner = MakePlanner(c);
  TebInputs in = ObstacleOnPath();
  in.start_velocity = {0.2, 0.0, 0.0};
  const TebPlan plan = PlanCycles(planner, in, 5);
  ASSERT_EQ(plan.status, TebStatus::kOk);
  for (const TebTrajectory& t : plan.alternatives) {
    const Band band = ToBand(t);
    ExpectWithinLimits(band, c, in.start_velocity.vx, true);
    for (int k = 0; k < band.NumSegments(); ++k) {
      EXPECT_LE(std::abs(KinematicsNhTerm::Residual(band, k)), kNhTol) << k;
    }
    for (int k = 0; k < band.NumPoses(); ++k) {
      EXPECT_GE((band.Position(k) - in.obstacles[0].position).norm() - 0.15,
                c.min_obstacle_dist - kDistTol);
    }
    // Ends fixed: robot pose and goal pose.
    EXPECT_EQ(band.X(0), 0.0);
    EXPECT_NEAR(band.X(band.NumPoses() - 1), 2.0, 1e-12);
    EXPECT_NEAR(AngleDiff(band.Theta(band.NumPoses() - 1), 0.0), 0.0, 1e-12);
  }
}

// A goal straight to the left: an omnidirectional walker side-steps, a differential one turns.
TEST(TebPlanner, OmnidirectionalUsesLateralMotionDifferentialNever) {
  TebInputs in;
  in.goal = {0.0, 0.8, 0.0};
  in.global_path = StraightPath({0, 0}, {0, 0.8});
  // A turn at 0.5 rad/s and 0.5 rad/s² (the defaults until session 11) makes the sidestep the
  // time-optimal answer for an omnidirectional band; at 1 rad/s turning and walking is as quick.
  TebConfig diff;
  diff.max_vel_theta = 0.5;
  diff.acc_lim_theta = 0.5;
  TebConfig omni = diff;
  omni.max_vel_y = 0.2;  // omnidirectional (DriveModeOf)
  omni.weight_kinematics_nh = 1.0;  // teb_local_planner's advice for holonomic robots
  TebPlanner pd = MakePlanner(diff), po = MakePlanner(omni);
  const TebPlan plan_d = PlanCycles(pd, in, 4), plan_o = PlanCycles(po, in, 4);
  ASSERT_EQ(plan_d.status, TebStatus::kOk);
  ASSERT_EQ(plan_o.status, TebStatus::kOk);
  const Band bd = ToBand(*plan_d.Selected()), bo = ToBand(*plan_o.Selected());
  // Omnidirectional: lateral command, heading kept, and faster than turn-walk-turn.
  EXPECT_GT(plan_o.command.vy, 0.02);
  double max_vy = 0.0, max_abs_yaw = 0.0;
  for (int k = 0; k < bo.NumSegments(); ++k) {
    const SegmentVelocity s = ComputeSegmentVelocity(bo, k, DriveModeOf(omni), omni.sigmoid_gain);
    max_vy = std::max(max_vy, s.vy);
    max_abs_yaw = std::max(max_abs_yaw, std::abs(bo.Theta(k)));
  }
  EXPECT_GT(max_vy, 0.5 * omni.max_vel_y);
  EXPECT_LT(bo.TotalTime(), bd.TotalTime());
  ExpectWithinLimits(bo, omni, 0.0, true);
  // Differential: no lateral command and every segment on an arc (non-holonomic residual small).
  EXPECT_EQ(plan_d.command.vy, 0.0);
  for (int k = 0; k < bd.NumSegments(); ++k) {
    EXPECT_LE(std::abs(KinematicsNhTerm::Residual(bd, k)), kNhTol) << k;
  }
  ExpectWithinLimits(bd, diff, 0.0, true);
}

// Also for any thread count: the alternatives are optimised side by side on 1, 2 or 3 threads.
TEST(TebPlanner, SameInputsGiveBitIdenticalBandsForAnyThreadCount) {
  TebConfig c1, c2, c3;
  c1.threads = 1;
  c2.threads = 2;
  c3.threads = 3;
  TebInputs in = ObstacleOnPath();
  in.obstacles.push_back({{1.6, -0.6}, 0.15, {0.0, 0.3}});
  TebPlanner a = MakePlanner(c1), b = MakePlanner(c2), d = MakePlanner(c3);
  for (int cycle = 0; cycle < 5; ++cycle) {
    const TebPlan pa = a.Plan(in), pb = b.Plan(in), pd = d.Plan(in);
    ASSERT_GE(pa.alternatives.size(), 2u);  // something to share out
    ASSERT_EQ(pa.alternatives.size(), pb.alternatives.size());
    ASSERT_EQ(pa.alternatives.size(), pd.alternatives.size());
    EXPECT_EQ(pa.selected, pb.selected);
    EXPECT_EQ(pa.selected, pd.selected);
    EXPECT_EQ(pa.evaluations, pb.evaluations);
    EXPECT_EQ(pa.evaluations, pd.evaluations);
    for (std::size_t i = 0; i < pa.alternatives.size(); ++i) {
      EXPECT_EQ(pa.alternatives[i].cost, pb.alternatives[i].cost);
      EXPECT_EQ(pa.alternatives[i].cost, pd.alternatives[i].cost);
      EXPECT_EQ(pa.alternatives[i].feasible, pd.alternatives[i].feasible);
      const auto& z = pd.alternatives[i].poses;
      ASSERT_EQ(pa.alternatives[i].poses.size(), z.size());
      for (std::size_t k = 0; k < z.size(); ++k) {
        EXPECT_EQ(pa.alternatives[i].poses[k].pose.x, z[k].pose.x);
        EXPECT_EQ(pa.alternatives[i].poses[k].pose.y, z[k].pose.y);
        EXPECT_EQ(pa.alternatives[i].poses[k].t, z[k].t);
      }
    }
    for (std::size_t i = 0; i < pa.alternatives.size(); ++i) {
      const auto& x = pa.alternatives[i].poses;
      const auto& y = pb.alternatives[i].poses;
      ASSERT_EQ(x.size(), y.size());
      for (std::size_t k = 0; k < x.size(); ++k) {
        EXPECT_EQ(x[k].pose.x, y[k].pose.x);
        EXPECT_EQ(x[k].pose.y, y[k].pose.y);
        EXPECT_EQ(x[k].pose.yaw, y[k].pose.yaw);
        EXPECT_EQ(x[k].t, y[k].t);
      }
    }
    EXPECT_EQ(pa.command.vx, pb.command.vx);
    EXPECT_EQ(pa.command.wz, pb.command.wz);
  }
}

// An obstacle on the path forces a detour while static; moving off the path (constant-velocity
// prediction along the band's time axis) it is gone by the time the robot gets there, so the
// predicted band stays straight and keeps clear of the predicted positions.
TEST(TebPlanner, MovingObstaclePredictionChangesTheBand) {
  TebConfig c;
  c.enable_homotopy_class_planning = false;
  TebInputs in;
  in.goal = {2.5, 0.0, 0.0};
  in.global_path = StraightPath({0, 0}, {2.5, 0});
  in.obstacles.push_back({{1.4, 0.05}, 0.15, {0.0, 0.0}});
  TebPlanner ps = MakePlanner(c), pm = MakePlanner(c);
  const TebPlan plan_s = PlanCycles(ps, in, 4);
  TebInputs moving = in;
  moving.obstacles[0].velocity = {0.0, 0.5};  // leaves the path: y ≈ 1.1 m when the robot passes
  const TebPlan plan_m = PlanCycles(pm, moving, 4);
  ASSERT_EQ(plan_s.status, TebStatus::kOk);
  ASSERT_EQ(plan_m.status, TebStatus::kOk);
  // Static: a detour around the obstacle (to the right, the shorter side), keeping clear.
  EXPECT_LT(MinY(*plan_s.Selected()), 0.05 - 0.15 - c.min_obstacle_dist + kDistTol);
  EXPECT_GE(BandClearance(ToBand(*plan_s.Selected()), in.obstacles, 0.01), c.min_obstacle_dist - kDistTol);
  // Moving: (nearly) straight, and clear of the predicted obstacle at every band time.
  EXPECT_LT(std::max(-MinY(*plan_m.Selected()), MaxY(*plan_m.Selected())), 0.1);
  double min_clear = 1e9;
  for (const TimedPose& p : plan_m.Selected()->poses) {
    min_clear = std::min(min_clear, (Eigen::Vector2d(p.pose.x, p.pose.y) -
                                     moving.obstacles[0].PositionAt(p.t)).norm() - 0.15);
  }
  EXPECT_GE(min_clear, c.min_obstacle_dist - kDistTol);
  EXPECT_TRUE(plan_m.Selected()->feasible);
}

TEST(TebPlanner, EnclosedGoalIsInfeasible) {
  TebConfig c;
  TebPlanner planner = MakePlanner(c);
  TebInputs in;
  in.goal = {2.0, 0.0, 0.0};
  in.global_path = StraightPath({0, 0}, {2.0, 0});
  for (int i = 0; i < 24; ++i) {  // a ring of posts, radius 0.5 m, around the goal
    const double a = 2.0 * M_PI * i / 24;
    in.obstacles.push_back({{2.0 + 0.5 * std::cos(a), 0.5 * std::sin(a)}, 0.05, {0.0, 0.0}});
  }
  const TebPlan plan = planner.Plan(in);
  EXPECT_EQ(plan.status, TebStatus::kNoFeasibleTrajectory);
  EXPECT_EQ(plan.command.vx, 0.0);
  EXPECT_EQ(plan.command.wz, 0.0);
  EXPECT_EQ(plan.Selected(), nullptr);
  EXPECT_FALSE(plan.alternatives.empty());
}

TEST(TebPlanner, GoalReachedWithinTolerance) {
  TebConfig c;
  c.xy_goal_tolerance = c.yaw_goal_tolerance = 0.2;  // teb_local_planner's (bipednav's are 0.05)
  TebPlanner planner = MakePlanner(c);
  TebInputs in;
  in.start = {1.0, 1.0, 0.1};
  in.goal = {1.1, 1.05, 0.0};
  EXPECT_EQ(planner.Plan(in).status, TebStatus::kGoalReached);
  in.goal.yaw = 0.5;  // position reached, yaw not: turn in place
  const TebPlan turn = planner.Plan(in);
  ASSERT_EQ(turn.status, TebStatus::kOk);
  EXPECT_GT(turn.command.wz, 0.0);
}

TEST(TebPlanner, CostmapFeasibilityCheckRejectsLethalCellsAhead) {
  TebConfig c;
  c.enable_homotopy_class_planning = false;
  TebPlanner planner = MakePlanner(c);
  TebInputs in;
  in.goal = {2.0, 0.0, 0.0};
  in.global_path = StraightPath({0, 0}, {2.0, 0});
  GridGeometry g;
  g.resolution = 0.05;
  g.origin_x = -2.0;
  g.origin_y = -2.0;
  g.width = 80;
  g.height = 80;
  CostGrid grid(g, cost::kFree);
  in.local_costmap = &grid;
  EXPECT_EQ(planner.Plan(in).status, TebStatus::kOk);
  // A lethal cell 0.4 m ahead, unknown to the obstacle list: the first poses' footprint hits it.
  grid.At(*g.WorldToCell(0.4, 0.0)) = cost::kLethal;
  planner.Reset();
  EXPECT_EQ(planner.Plan(in).status, TebStatus::kNoFeasibleTrajectory);
}

TEST(TebPlanner, HysteresisKeepsTheSelectedClass) {
  TebConfig c;
  TebPlanner planner = MakePlanner(c);
  TebInputs in = ObstacleOnPath();
  in.obstacles[0].position.y() = 0.0;  // symmetric: both sides cost about the same
  TebPlan plan = planner.Plan(in);
  ASSERT_EQ(plan.status, TebStatus::kOk);
  const bool first_left = MaxY(*plan.Selected()) > 0.1;
  for (int i = 0; i < 6; ++i) {
    in.obstacles[0].position.y() = (i % 2 == 0 ? 0.01 : -0.01);  // jitter across the path
    plan = planner.Plan(in);
    ASSERT_EQ(plan.status, TebStatus::kOk);
    EXPECT_EQ(MaxY(*plan.Selected()) > 0.1, first_left) << i;
  }
}

TEST(TebPlanner, NonFiniteInputIsRejected) {
  TebPlanner planner = MakePlanner(TebConfig{});
  TebInputs in;
  in.goal = {1.0, 0.0, 0.0};
  in.start.x = std::nan("");
  const TebPlan plan = planner.Plan(in);
  EXPECT_EQ(plan.status, TebStatus::kInvalidInput);
  EXPECT_EQ(plan.command.vx, 0.0);
  in.start.x = 0.0;
  in.obstacles.push_back({{0.5, 0.5}, 0.1, {std::numeric_limits<double>::infinity(), 0.0}});
  EXPECT_EQ(planner.Plan(in).status, TebStatus::kInvalidInput);
}

TEST(TebPlanner, CreateRejectsBadConfig) {
  TebConfig c;
  c.max_vel_x = -1.0;
  EXPECT_FALSE(TebPlanner::Create(c).ok());
  c = TebConfig{};
  c.dt_hysteresis = c.dt_ref;
  EXPECT_FALSE(TebPlanner::Create(c).ok());
  EXPECT_TRUE(TebPlanner::Create(TebConfig{}).ok());
}

// A via-point beside a straight band pulls the band through it; without it the band stays put.
TEST(TebOptimizer, ViaPointPullsTheBand) {
  TebConfig c;
  c.weight_viapoint = 10.0;
  c.no_outer_iterations = 4;
  const std::vector<Eigen::Vector2d> line = {{0, 0}, {2.0, 0}};
  const std::vector<Eigen::Vector2d> via = {{1.0, 0.3}};
  auto nearest = [&](const Band& b) {
    double best = 1e9;
    for (int k = 0; k < b.NumPoses(); ++k) best = std::min(best, (b.Position(k) - via[0]).norm());
    return best;
  };
  Band with = InitBandAlongPath(line, 0.0, 0.0, c), without = with;
  ProblemInputs in;
  for (int cycle = 0; cycle < 3; ++cycle) OptimizeBand(without, in, c);
  in.via_points = &via;
  for (int cycle = 0; cycle < 3; ++cycle) OptimizeBand(with, in, c);  // three warm-started cycles
  EXPECT_GT(nearest(without), 0.29);
  EXPECT_LT(nearest(with), 0.1);
}

}  // namespace
}  // namespace bipednav::planning
