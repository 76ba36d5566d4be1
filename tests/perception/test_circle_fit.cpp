// FitCircle against analytic circles: exact arcs (of 60°, 180° and 360°) far from the origin
// recover centre and radius to rounding; a noisy half circle within the noise's reach; the
// reported RMS against the brute-force RMS of |p − c| − R; too few and collinear points give none.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "nav/perception/circle_fit.hpp"

namespace bipednav::perception {
namespace {

std::vector<Eigen::Vector2d> Arc(const Eigen::Vector2d& centre, double radius, double from, double to, int n) {
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k < n; ++k) {
    const double a = from + (to - from) * k / (n - 1);
    out.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return out;
}

std::optional<Circle> Fit(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  CircleMoments m(points.empty() ? mean : Eigen::Vector2d(mean / static_cast<double>(points.size())));
  for (const auto& p : points) m.Add(p);
  return FitCircle(m);
}

TEST(CircleFit, ExactArcsFarFromTheOriginAreRecovered) {
  const Eigen::Vector2d centre(1234.5, -876.25);
  for (const double span : {M_PI / 3.0, M_PI, 2.0 * M_PI}) {
    const auto c = Fit(Arc(centre, 0.25, 0.3, 0.3 + span, 50));
    ASSERT_TRUE(c.has_value()) << span;
    EXPECT_NEAR((c->centre - centre).norm(), 0.0, 1e-6) << span;
    EXPECT_NEAR(c->radius, 0.25, 1e-6) << span;
    EXPECT_NEAR(c->rms, 0.0, 1e-5) << span;
  }
}

TEST(CircleFit, ANoisyHalfCircleAndItsResidual) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  const Eigen::Vector2d centre(3.0, 2.0);
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 2000; ++k) {
    const double a = M_PI * k / 1999.0;
    points.push_back(centre + (0.25 + noise(rng)) * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  const auto c = Fit(points);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR((c->centre - centre).norm(), 0.0, 0.005);
  EXPECT_NEAR(c->radius, 0.25, 0.005);
  double sum = 0.0;
  for (const auto& p : points) sum += std::pow((p - c->centre).norm() - c->radius, 2);
  const double rms = std::sqrt(sum / points.size());
  EXPECT_NEAR(c->rms, rms, 0.1 * rms);
  EXPECT_NEAR(rms, 0.01, 0.002);
}

TEST(CircleFit, TooFewOrCollinearPointsGiveNone) {
  EXPECT_FALSE(Fit({}).has_value());
  EXPECT_FALSE(Fit({{0.0, 0.0}, {1.0, 1.0}}).has_value());
  std::vector<Eigen::Vector2d> line;
  for (int k = 0; k < 20; ++k) line.emplace_back(5.0 + 0.1 * k, 2.0 - 0.05 * k);
  EXPECT_FALSE(Fit(line).has_value());
}

}  // namespace
}  // namespace bipednav::perception
