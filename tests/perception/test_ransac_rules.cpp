// The paper's RANSAC rules in isolation: iteration count N(α, ε), plane construction, inlier
// scoring and the tie-break (most inliers, then smallest std-dev of inlier distances).
#include <gtest/gtest.h>

#include <cmath>

#include "nav/perception/ransac_ground_segmenter.hpp"

namespace bipednav::perception {
namespace {

TEST(RansacIterations, MatchesHandComputedValues) {
  // log(1-α)/log(1-(1-ε)^3), by hand: 34.49, 17.24, 10.96, 109.45, 573.34.
  EXPECT_EQ(RansacIterations(0.99, 0.5), 34);
  EXPECT_EQ(RansacIterations(0.90, 0.5), 17);
  EXPECT_EQ(RansacIterations(0.99, 0.3), 11);
  EXPECT_EQ(RansacIterations(0.95, 0.7), 109);
  EXPECT_EQ(RansacIterations(0.99, 0.8), 573);
  EXPECT_EQ(RansacIterations(0.99, 0.0), 1);  // no outliers: one sample suffices
}

TEST(RansacIterations, SegmenterCapsAtMaxIterations) {
  GroundSegmenterConfig c;
  c.epsilon = 0.8;
  c.max_iterations = 100;
  auto s = RansacGroundSegmenter::Create(c);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->iterations(), 100);
  c.max_iterations = 1000;
  EXPECT_EQ(RansacGroundSegmenter::Create(c)->iterations(), 573);
}

TEST(RansacConfig, RejectsInvalidValues) {
  GroundSegmenterConfig c;
  c.alpha = 1.0;
  EXPECT_FALSE(RansacGroundSegmenter::Create(c).ok());
  c = GroundSegmenterConfig{};
  c.epsilon = 1.0;
  EXPECT_FALSE(RansacGroundSegmenter::Create(c).ok());
  c = GroundSegmenterConfig{};
  c.distance_threshold = 0.0;
  EXPECT_FALSE(RansacGroundSegmenter::Create(c).ok());
  c = GroundSegmenterConfig{};
  c.max_ground_tilt = M_PI / 2;
  EXPECT_FALSE(RansacGroundSegmenter::Create(c).ok());
}

TEST(PlaneFromPoints, UnitUpwardNormalAndCollinearRejected) {
  // Plane z = 0.5 x + 1 through three points; clockwise order must still give an upward normal.
  const auto p = PlaneFromPoints({0, 0, 1}, {0, 1, 1}, {1, 0, 1.5});
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->normal.norm(), 1.0, 1e-6);
  EXPECT_GT(p->normal.z(), 0.0);
  const float k = 1.0f / std::sqrt(1.25f);
  EXPECT_NEAR(p->normal.x(), -0.5f * k, 1e-6);
  EXPECT_NEAR(p->normal.z(), k, 1e-6);
  EXPECT_NEAR(p->Distance({2, 5, 2}), 0.0, 1e-6);
  EXPECT_NEAR(p->Distance({0, 0, 2}), k, 1e-6);  // 1 m above along z → k along the normal
  EXPECT_FALSE(PlaneFromPoints({0, 0, 0}, {1, 1, 1}, {2, 2, 2}).has_value());
  EXPECT_FALSE(PlaneFromPoints({0, 0, 0}, {0, 0, 0}, {1, 0, 0}).has_value());
}

TEST(ScorePlane, CountsInliersUnderThresholdAndTheirStdDev) {
  const PointList pts = {{0, 0, 0.0f}, {1, 0, 0.02f}, {2, 0, -0.02f}, {3, 0, 0.05f}, {4, 0, 1.0f}};
  Plane z0;
  const PlaneScore s = ScorePlane(pts, z0, 0.04);
  EXPECT_EQ(s.inliers, 3u);
  // |D| = {0, 0.02, 0.02}: mean 0.01333, population std-dev sqrt(0.0002667 - 0.0001778) = 0.009428.
  EXPECT_NEAR(s.inlier_stddev, 0.0094281, 1e-5);
}

// Two sets of 10 points: A near z = 0 with |D| alternating {0, 0.02} for the plane z = 0
// (std-dev 0.01) and B near z = 1 with |D| alternating {0, 0.03} for the plane z = 1 (0.015).
PointList TieCloud() {
  PointList pts;
  for (int k = 0; k < 10; ++k) pts.emplace_back(0.1f * k, 0.0f, (k % 2) ? 0.02f : 0.0f);
  for (int k = 0; k < 10; ++k) pts.emplace_back(0.1f * k, 1.0f, (k % 2) ? 1.03f : 1.0f);
  return pts;
}
Plane Horizontal(float z) {
  Plane p;
  p.d = -z;
  return p;
}

TEST(TieBreak, EqualInliersGoToSmallestStdDev) {
  const PointList pts = TieCloud();
  PlaneScore best;
  // Both planes have 10 inliers (threshold 0.04); z = 0 has the smaller std-dev, in either order.
  EXPECT_EQ(SelectBestPlane(pts, {Horizontal(1.0f), Horizontal(0.0f)}, 0.04, &best), 1u);
  EXPECT_EQ(best.inliers, 10u);
  EXPECT_NEAR(best.inlier_stddev, 0.01, 1e-6);
  EXPECT_EQ(SelectBestPlane(pts, {Horizontal(0.0f), Horizontal(1.0f)}, 0.04), 0u);
  // z = 0.01 sees A at |D| = 0.01 exactly: std-dev 0, beats z = 0 at equal count.
  EXPECT_EQ(SelectBestPlane(pts, {Horizontal(0.0f), Horizontal(0.01f), Horizontal(1.0f)}, 0.04, &best), 1u);
  EXPECT_NEAR(best.inlier_stddev, 0.0, 1e-6);
}

TEST(TieBreak, MoreInliersWinOverSmallerStdDev) {
  PointList pts = TieCloud();
  pts.emplace_back(2.0f, 1.0f, 1.035f);  // an 11th inlier for z = 1, at a large distance
  EXPECT_EQ(SelectBestPlane(pts, {Horizontal(0.01f), Horizontal(1.0f)}, 0.04), 1u);
  PlaneScore a{10, 0.0};
  PlaneScore b{11, 0.5};
  EXPECT_TRUE(IsBetterPlane(b, a));
  EXPECT_FALSE(IsBetterPlane(a, b));
  EXPECT_FALSE(IsBetterPlane(a, a));  // strict: a full tie keeps the earlier plane
  EXPECT_FALSE(SelectBestPlane(pts, {}, 0.04).has_value());
}

}  // namespace
}  // namespace bipednav::perception

namespace bipednav::perception {
namespace {

TEST(RefitPlane, RecoversTheAnalyticPlaneFromItsBandAndIgnoresPointsOutside) {
  // Points exactly on z = 0.1 + 0.05 x - 0.02 y, plus far-off points that must not pull the fit.
  const Eigen::Vector3f n_true = Eigen::Vector3f(-0.05f, 0.02f, 1.0f).normalized();
  PointList pts;
  for (float x = 0.0f; x <= 3.0f; x += 0.1f) {
    for (float y = -1.0f; y <= 1.0f; y += 0.1f) pts.emplace_back(x, y, 0.1f + 0.05f * x - 0.02f * y);
  }
  for (int k = 0; k < 50; ++k) pts.emplace_back(0.05f * k, 0.3f, 0.8f);  // a box top, 0.7 m up
  Plane start;  // z = 0.1: every floor point lies within 0.2 m of it, the box top does not
  start.d = -0.1f;
  const std::optional<Plane> p = RefitPlane(pts, start, 0.2);
  ASSERT_TRUE(p.has_value());
  EXPECT_GT(p->normal.dot(n_true), 1.0f - 1e-6f);
  EXPECT_GT(p->normal.z(), 0.0f);
  EXPECT_NEAR(p->Distance({1.0f, 0.5f, 0.1f + 0.05f - 0.01f}), 0.0f, 1e-5);
}

TEST(RefitPlane, TooFewOrCollinearInliersGiveNoPlane) {
  Plane z0;
  EXPECT_FALSE(RefitPlane({{0, 0, 0}, {1, 0, 0}}, z0, 0.1).has_value());
  EXPECT_FALSE(RefitPlane({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, z0, 0.1).has_value());
  EXPECT_FALSE(RefitPlane({{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}, z0, 0.1).has_value()) << "none in the band";
}

TEST(RansacConfig, RejectsNegativeRefineIterations) {
  GroundSegmenterConfig c;
  c.refine_iterations = -1;
  const auto s = RansacGroundSegmenter::Create(c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("refine_iterations"), std::string::npos);
}

}  // namespace
}  // namespace bipednav::perception
