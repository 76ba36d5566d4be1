// Footprint distances against brute force over a dense sampling of the shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sim/scenario/footprint.hpp"

namespace bipednav::sim {
namespace {

double BruteForceBoxDistance(const Obstacle& box, const Eigen::Vector2d& c,
                             const Eigen::Vector2d& p) {
  const double cs = std::cos(box.yaw);
  const double sn = std::sin(box.yaw);
  double best = std::numeric_limits<double>::infinity();
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double lx = (i / double(n) - 0.5) * box.size.x();
      const double ly = (j / double(n) - 0.5) * box.size.y();
      const Eigen::Vector2d q = c + Eigen::Vector2d(cs * lx - sn * ly, sn * lx + cs * ly);
      best = std::min(best, (q - p).norm());
    }
  }
  return best;
}

TEST(Footprint, RotatedBoxDistanceMatchesBruteForce) {
  Obstacle box;
  box.shape = ObstacleShape::kBox;
  box.size = {1.0, 0.4};
  box.yaw = 0.6;
  const Eigen::Vector2d center(2.0, -1.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 30; ++k) {
    const Eigen::Vector2d p = center + Eigen::Vector2d(u(rng), u(rng));
    // The sample grid spacing (<= 2.5 mm) bounds the brute force error.
    EXPECT_NEAR(DistanceToObstacle(box, center, p), BruteForceBoxDistance(box, center, p), 3e-3)
        << p.transpose();
  }
}

TEST(Footprint, CylinderDistanceAndInside) {
  Obstacle cyl;
  cyl.radius = 0.25;
  EXPECT_NEAR(DistanceToObstacle(cyl, {1, 1}, {1, 2}), 0.75, 1e-12);
  EXPECT_NEAR(DistanceToObstacle(cyl, {1, 1}, {1.6, 1.8}), 0.75, 1e-12);
  EXPECT_EQ(DistanceToObstacle(cyl, {1, 1}, {1.1, 1.0}), 0.0);
}

TEST(Footprint, DistanceInsideWalls) {
  const Walls walls{{0.0, 0.0}, {6.0, 4.0}};
  EXPECT_NEAR(DistanceInsideWalls(walls, {1.0, 2.0}), 1.0, 1e-12);
  EXPECT_NEAR(DistanceInsideWalls(walls, {5.5, 3.9}), 0.1, 1e-12);
  EXPECT_LT(DistanceInsideWalls(walls, {7.0, 2.0}), 0.0);
}

}  // namespace
}  // namespace bipednav::sim
