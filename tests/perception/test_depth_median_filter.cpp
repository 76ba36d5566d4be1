// DepthMedianFilter: the median rule on hand-made range images (outlier, edge, missing pixels,
// near points, clouds without pixel indices) and its noise reduction against the theoretical
// efficiency of a 9-sample median (σ_median ≈ σ · sqrt(π / 18) ≈ 0.42 σ for Gaussian noise).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav/perception/depth_median_filter.hpp"

namespace bipednav::perception {
namespace {

// Unit ray direction of pixel (u, v) of a small image (a 60° x 40° pinhole).
Eigen::Vector3f Direction(int u, int v, int w, int h) {
  const float fx = 0.5f * static_cast<float>(w) / std::tan(0.5236f);
  const float fy = 0.5f * static_cast<float>(h) / std::tan(0.349f);
  return Eigen::Vector3f(1.0f, -(u + 0.5f - 0.5f * w) / fx, -(v + 0.5f - 0.5f * h) / fy).normalized();
}

// A w x h organised cloud with the given range per pixel (range <= 0: no return).
template <class RangeOf>
DepthCloud Image(int w, int h, RangeOf range_of) {
  DepthCloud c;
  c.width = w;
  c.height = h;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float r = range_of(u, v);
      if (r <= 0.0f) continue;
      c.points.push_back(r * Direction(u, v, w, h));
      c.pixels.push_back(v * w + u);
    }
  }
  return c;
}

DepthMedianFilter Filter(int window = 3, double min_range = 1.0) {
  DepthMedianConfig c;
  c.window = window;
  c.min_range = min_range;
  return DepthMedianFilter::Create(c).value();
}

TEST(DepthMedianFilter, RejectsInvalidConfig) {
  for (int window : {0, 2, 4, 11, -3}) {
    DepthMedianConfig c;
    c.window = window;
    const auto f = DepthMedianFilter::Create(c);
    ASSERT_FALSE(f.ok()) << window;
    EXPECT_NE(f.error().find("window"), std::string::npos);
  }
  DepthMedianConfig c;
  c.min_range = -0.1;
  EXPECT_FALSE(DepthMedianFilter::Create(c).ok());
  c.min_range = std::nan("");
  EXPECT_FALSE(DepthMedianFilter::Create(c).ok());
}

TEST(DepthMedianFilter, LoneOutlierTakesItsNeighboursRangeAlongItsOwnRay) {
  const DepthCloud c = Image(5, 5, [](int u, int v) { return (u == 2 && v == 2) ? 2.5f : 2.0f; });
  auto f = Filter();
  const std::vector<Eigen::Vector3f>& out = f.Apply(c);
  ASSERT_EQ(out.size(), c.points.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_NEAR(out[k].norm(), 2.0f, 1e-5) << k;
    EXPECT_NEAR(out[k].normalized().dot(c.points[k].normalized()), 1.0f, 1e-6) << "direction kept";
  }
}

TEST(DepthMedianFilter, StraightDepthEdgeIsUnchanged) {
  // Left columns at 1.5 m, right at 2.5 m: every 3x3 window has a majority on its own side.
  const DepthCloud c = Image(8, 6, [](int u, int) { return u < 4 ? 1.5f : 2.5f; });
  auto f = Filter();
  const std::vector<Eigen::Vector3f>& out = f.Apply(c);
  for (std::size_t k = 0; k < out.size(); ++k) EXPECT_NEAR(out[k].norm(), c.points[k].norm(), 1e-6) << k;
}

TEST(DepthMedianFilter, OutputIsAlwaysOneOfTheWindowsRanges) {
  // A checkerboard of two depths: the median must pick one of them, never a value in between.
  const DepthCloud c = Image(7, 7, [](int u, int v) { return (u + v) % 2 ? 1.2f : 2.8f; });
  auto f = Filter();
  for (const Eigen::Vector3f& p : f.Apply(c)) {
    const float r = p.norm();
    EXPECT_TRUE(std::fabs(r - 1.2f) < 1e-5f || std::fabs(r - 2.8f) < 1e-5f) << r;
  }
}

TEST(DepthMedianFilter, MissingPixelsDoNotVote) {
  // Only pixels (1,1) at 2.0, (2,1) at 2.2 and (3,1) at 2.9 return: (2,1)'s window holds all
  // three, median 2.2; (1,1) sees {2.0, 2.2}: the lower median, 2.0.
  const DepthCloud c = Image(5, 3, [](int u, int v) {
    if (v != 1) return 0.0f;
    return u == 1 ? 2.0f : u == 2 ? 2.2f : u == 3 ? 2.9f : 0.0f;
  });
  ASSERT_EQ(c.points.size(), 3u);
  auto f = Filter();
  const std::vector<Eigen::Vector3f>& out = f.Apply(c);
  EXPECT_NEAR(out[0].norm(), 2.0f, 1e-5);
  EXPECT_NEAR(out[1].norm(), 2.2f, 1e-5);
  EXPECT_NEAR(out[2].norm(), 2.2f, 1e-5);
}

TEST(DepthMedianFilter, NearPointsAndCloudsWithoutPixelsPassUnchanged) {
  const DepthCloud near = Image(5, 5, [](int u, int v) { return (u == 2 && v == 2) ? 0.9f : 0.5f; });
  auto f = Filter(3, 1.0);
  const std::vector<Eigen::Vector3f>& a = f.Apply(near);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], near.points[k]);

  DepthCloud no_pixels = Image(5, 5, [](int u, int v) { return (u == 2 && v == 2) ? 2.5f : 2.0f; });
  no_pixels.pixels.clear();
  const std::vector<Eigen::Vector3f>& b = f.Apply(no_pixels);
  EXPECT_EQ(&b, &no_pixels.points);

  DepthCloud bad_index = Image(5, 5, [](int, int) { return 2.0f; });
  bad_index.pixels.back() = 25;  // outside 5 x 5
  EXPECT_EQ(&f.Apply(bad_index), &bad_index.points);

  auto off = Filter(1);
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(&off.Apply(near), &near.points);
}

TEST(DepthMedianFilter, CutsIndependentRangeNoiseAsA9SampleMedian) {
  const int w = 120, h = 80;
  const float truth = 2.5f, sigma = 0.0225f;  // the D430 model's σ at 2.5 m
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, sigma);
  const DepthCloud c = Image(w, h, [&](int, int) { return truth + noise(rng); });
  auto f = Filter();
  const std::vector<Eigen::Vector3f>& out = f.Apply(c);
  double raw = 0.0, filtered = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const int u = c.pixels[k] % w, v = c.pixels[k] / w;
    if (u == 0 || v == 0 || u == w - 1 || v == h - 1) continue;  // full windows only
    raw += std::pow(c.points[k].norm() - truth, 2.0);
    filtered += std::pow(out[k].norm() - truth, 2.0);
    ++n;
  }
  const double raw_sd = std::sqrt(raw / n), filtered_sd = std::sqrt(filtered / n);
  EXPECT_NEAR(raw_sd, sigma, 0.05 * sigma);
  // sqrt(π / 18) = 0.418 for a median of 9 independent Gaussian samples.
  EXPECT_NEAR(filtered_sd / raw_sd, 0.418, 0.05);
}

}  // namespace
}  // namespace bipednav::perception
