// Analytic gradients of every TEB cost term (and of the whole objective) against central finite
// differences, on random bands where every penalty is active, in both drive modes.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "nav/planning/teb/teb_problem.hpp"

namespace bipednav::planning {
namespace {

// A wiggly band along +x with random yaw, spacing and ΔT: velocities and accelerations exceed the
// limits on many segments, some segments go backwards, so each penalty branch is exercised.
Band RandomBand(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Pose2D> poses;
  std::vector<double> dts;
  double x = 0.0;
  for (int k = 0; k < n; ++k) {
    poses.push_back({x, 0.3 * u(rng), 0.6 * u(rng)});
    x += 0.15 + 0.12 * u(rng);
    if (k + 1 < n) dts.push_back(0.25 + 0.2 * u(rng));
  }
  return Band::FromPoses(poses, dts);
}

ObstacleList Obstacles() {
  ObstacleList obs;
  obs.push_back({{0.8, 0.35}, 0.1, {0.0, 0.0}});
  obs.push_back({{1.4, -0.3}, 0.0, {0.0, 0.0}});
  obs.push_back({{0.5, -0.2}, 0.05, {0.0, 0.0}});
  obs.push_back({{2.2, 0.6}, 0.15, {-0.3, -0.25}});  // moving
  obs.push_back({{0.2, -0.9}, 0.1, {0.2, 0.5}});     // moving
  return obs;
}

Eigen::VectorXd NumericGradient(const TebProblem& pr, const CostTerm& term, const Band& band, double h) {
  Eigen::VectorXd g(band.b.size());
  for (int i = 0; i < band.b.size(); ++i) {
    Band p = band, m = band;
    p.b[i] += h;
    m.b[i] -= h;
    g[i] = (pr.EvaluateTerm(term, p, nullptr) - pr.EvaluateTerm(term, m, nullptr)) / (2.0 * h);
  }
  return g;
}

std::string TermName(const CostTerm& t) {
  static const char* names[] = {"TimeOptimal", "KinematicsNh", "ForwardDrive", "Velocity",
                                "Acceleration", "TebObstacle", "DynamicObstacle", "ViaPoint"};
  return names[t.index()];
}

class GradientTest : public ::testing::TestWithParam<DriveMode> {};

TEST_P(GradientTest, EveryTermAndTheObjectiveMatchCentralDifferences) {
  TebConfig c;
  c.max_vel_y = GetParam() == DriveMode::kOmnidirectional ? 0.2 : 0.0;  // DriveModeOf
  c.weight_viapoint = 2.0;
  std::mt19937_64 rng(42);
  const ObstacleList obs = Obstacles();
  const std::vector<Eigen::Vector2d> via = {{0.6, 0.2}, {1.5, -0.1}};
  ProblemInputs in;
  in.start_velocity = {0.3, 0.1, -0.2};
  in.goal_is_final = true;
  in.obstacles = &obs;
  in.via_points = &via;
  std::vector<bool> seen(std::variant_size_v<CostTerm>, false);
  for (int trial = 0; trial < 20; ++trial) {
    const Band band = RandomBand(rng, 6 + trial % 8);
    const TebProblem pr = BuildProblem(band, in, c);
    for (const CostTerm& t : pr.terms) {
      Eigen::VectorXd g;
      const double f = pr.EvaluateTerm(t, band, &g);
      if (f > 0.0) seen[t.index()] = true;
      const Eigen::VectorXd gn = NumericGradient(pr, t, band, 1e-6);
      const double scale = 1.0 + gn.cwiseAbs().maxCoeff();
      EXPECT_LT((g - gn).cwiseAbs().maxCoeff(), 1e-5 * scale)
          << TermName(t) << " trial " << trial << "\nanalytic " << g.transpose()
          << "\nnumeric  " << gn.transpose();
    }
    // The whole objective.
    Eigen::VectorXd g;
    pr.Evaluate(band, &g);
    Eigen::VectorXd gn(band.b.size());
    for (int i = 0; i < band.b.size(); ++i) {
      Band p = band, m = band;
      p.b[i] += 1e-6;
      m.b[i] -= 1e-6;
      gn[i] = (pr.Evaluate(p, nullptr) - pr.Evaluate(m, nullptr)) / 2e-6;
    }
    EXPECT_LT((g - gn).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + gn.cwiseAbs().maxCoeff())) << trial;
  }
  // Every term of this mode was active (non-zero) at least once, so the check was not vacuous.
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const bool forward_drive_term = i == 2;
    if (DriveModeOf(c) == DriveMode::kOmnidirectional && forward_drive_term) continue;
    EXPECT_TRUE(seen[i]) << "term " << i << " never active";
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, GradientTest,
                         ::testing::Values(DriveMode::kDifferential, DriveMode::kOmnidirectional));

TEST(TermBuild, WeightZeroTermsAreSkipped) {
  TebConfig c;
  c.weight_obstacle = 0.0;
  c.weight_kinematics_nh = 0.0;
  const ObstacleList obs = {{{0.5, 0.1}, 0.1, {0.0, 0.0}}};
  ProblemInputs in;
  in.obstacles = &obs;
  std::mt19937_64 rng(1);
  const std::vector<CostTerm> terms = BuildProblem(RandomBand(rng, 8), in, c).terms;
  bool has_inflation = false;
  for (const CostTerm& t : terms) {
    EXPECT_FALSE(std::holds_alternative<KinematicsNhTerm>(t));
    if (const auto* o = std::get_if<ObstacleTerm>(&t)) {
      EXPECT_EQ(o->weight, 0.0);  // only the inflation buffer remains
      has_inflation = o->weight_inflation > 0.0;
    }
  }
  EXPECT_TRUE(has_inflation);
  c.weight_inflation = 0.0;  // and with both weights 0 the term is gone
  for (const CostTerm& t : BuildProblem(RandomBand(rng, 8), in, c).terms) {
    EXPECT_FALSE(std::holds_alternative<ObstacleTerm>(t));
  }
}

}  // namespace
}  // namespace bipednav::planning
