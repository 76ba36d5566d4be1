// The safety monitor's grid of obstacle centres (sim/world/point_grid.hpp) against brute force:
// the nearest accepted point from queries inside, around and far outside the grid, with filters
// that accept all, some or none of the points, over clustered and spread-out point sets; and
// boxes that visit every point inside them, each once.
#include "sim/world/point_grid.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace bipednav::sim {
namespace {

std::vector<Eigen::Vector2d> RandomPoints(std::mt19937_64& rng, int n, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < n; ++i) points.emplace_back(u(rng), u(rng));
  return points;
}

TEST(PointGridTest, NearestEqualsBruteForceInsideAndOutside) {
  std::mt19937_64 rng(4);
  int queries = 0, far_out = 0;
  for (const double spread : {0.5, 10.0, 30.0, 5000.0}) {
    for (const int n : {1, 7, 600}) {
      const std::vector<Eigen::Vector2d> points = RandomPoints(rng, n, spread);
      const PointGrid grid(points, 2.0);
      EXPECT_LE(grid.cells_x(), PointGrid::kMaxCellsPerAxis);
      EXPECT_LE(grid.cells_y(), PointGrid::kMaxCellsPerAxis);
      std::uniform_real_distribution<double> q(-1.5 * spread - 5.0, 1.5 * spread + 5.0);
      for (int k = 0; k < 300; ++k, ++queries) {
        const Eigen::Vector2d p(q(rng), q(rng));
        far_out += std::abs(p.x()) > spread || std::abs(p.y()) > spread;
        for (const int modulus : {1, 3, 1000000}) {  // accept all, a third, (nearly) none
          auto accept = [&](int i) { return i % modulus == 0 && (modulus < 1000000 || i > 0); };
          double brute = std::numeric_limits<double>::infinity();
          for (int i = 0; i < n; ++i) {
            if (accept(i)) brute = std::min(brute, (points[i] - p).squaredNorm());
          }
          ASSERT_EQ(grid.NearestSquaredDistance(p, accept), brute) << "spread " << spread << " n " << n << " query " << k;
        }
      }
    }
  }
  EXPECT_GT(far_out, queries / 4);
  const PointGrid empty({}, 2.0);
  EXPECT_TRUE(std::isinf(empty.NearestSquaredDistance(Eigen::Vector2d::Zero(), [](int) { return true; })));
}

TEST(PointGridTest, BoxesVisitEveryPointInsideThemOnce) {
  std::mt19937_64 rng(8);
  const std::vector<Eigen::Vector2d> points = RandomPoints(rng, 500, 20.0);
  const PointGrid grid(points, 2.0);
  std::uniform_real_distribution<double> c(-30.0, 30.0), h(0.0, 8.0);
  int inside_total = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d centre(c(rng), c(rng)), half(h(rng), h(rng));
    const Eigen::Vector2d lo = centre - half, hi = centre + half;
    std::multiset<int> seen;
    grid.ForEachInBox(lo, hi, [&](int i) { seen.insert(i); });
    for (int i : seen) {
      EXPECT_EQ(seen.count(i), 1u);
    }
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      const bool inside = (points[i].array() >= lo.array()).all() && (points[i].array() <= hi.array()).all();
      inside_total += inside;
      if (inside) {
        EXPECT_EQ(seen.count(i), 1u) << "box " << k << " point " << i;
      }
    }
    // A superset, but not everything: the visited cells are those the box overlaps.
    for (int i : seen) {
      EXPECT_LE((points[i] - centre).cwiseAbs().maxCoeff(), half.maxCoeff() + 2.0 * std::sqrt(2.0) * grid.cell());
    }
  }
  EXPECT_GT(inside_total, 1000);
}

}  // namespace
}  // namespace bipednav::sim
