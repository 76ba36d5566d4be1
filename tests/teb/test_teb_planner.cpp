// Behaviour of the TEB planner against independent truth: time-optimal bang-bang profiles,
// analytic clearances, kinematic residuals, bitwise repeatability.
#include <gtest/gtest.h>

#include <cmath>

#include "nav/planning/teb/feasibility.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"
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
    s.push_back(ComputeSegmentVelocity(band, k, c.drive_mode, c.sigmoid_gain));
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
    const double v0 = ComputeSegmentVelocity(band, k, c.drive_mode, c.sigmoid_gain).vx;
    const double v1 = ComputeSegmentVelocity(band, k + 1, c.drive_mode, c.sigmoid_gain).vx;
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

}  // namespace
}  // namespace bipednav::planning
