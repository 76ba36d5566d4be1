// Grid geometry at the map edges, the world lattice, world-fixed resampling and Bresenham lines.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "nav/mapping/bresenham.hpp"
#include "nav/mapping/grid_resample.hpp"

namespace bipednav::mapping {
namespace {

TEST(GridGeometry, WorldCellRoundTripsAtTheEdges) {
  GridGeometry g;
  g.resolution = 0.05;
  g.origin_x = -3.0;
  g.origin_y = 1.25;
  g.width = 120;
  g.height = 80;
  const Cell corners[] = {{0, 0}, {119, 0}, {0, 79}, {119, 79}, {60, 40}};
  for (const Cell& c : corners) {
    const auto back = g.WorldToCell(g.CellCenterX(c.i), g.CellCenterY(c.j));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(*back, c);
    EXPECT_EQ(g.CellOf(g.Index(c)), c);
  }
  const double eps = 1e-9;
  EXPECT_EQ(*g.WorldToCell(-3.0 + eps, 1.25 + eps), (Cell{0, 0}));
  EXPECT_EQ(*g.WorldToCell(-3.0 + 6.0 - eps, 1.25 + 4.0 - eps), (Cell{119, 79}));
  EXPECT_FALSE(g.WorldToCell(-3.0 - eps, 2.0).has_value());
  EXPECT_FALSE(g.WorldToCell(0.0, 1.25 - eps).has_value());
  EXPECT_FALSE(g.WorldToCell(3.0 + eps, 2.0).has_value());
  EXPECT_FALSE(g.WorldToCell(0.0, 5.25 + eps).has_value());
}

TEST(LatticeGeometry, OriginOnMultiplesOfResolutionAndCovers) {
  const GridGeometry g = LatticeGeometry(0.1, -1.23, 0.47, 2.01, 0.52);
  EXPECT_NEAR(g.origin_x, -1.3, 1e-12);
  EXPECT_NEAR(g.origin_y, 0.4, 1e-12);
  EXPECT_EQ(g.width, 34);   // cells -13 ... 20
  EXPECT_EQ(g.height, 2);   // cells 4 ... 5
  EXPECT_TRUE(g.WorldToCell(-1.23, 0.47).has_value());
  EXPECT_TRUE(g.WorldToCell(2.01, 0.52).has_value());
}

TEST(ResampleWorldFixed, MatchesPerCellWorldLookup) {
  std::mt19937_64 rng(4);
  std::uniform_int_distribution<int> val(0, 255);
  std::uniform_int_distribution<int> shift(-12, 12);
  GridGeometry from;
  from.resolution = 0.05;
  from.origin_x = 0.5;
  from.origin_y = -1.0;
  from.width = 17;
  from.height = 11;
  std::vector<std::uint8_t> cells(from.size());
  for (auto& c : cells) c = static_cast<std::uint8_t>(val(rng));
  for (int trial = 0; trial < 50; ++trial) {
    GridGeometry to = from;
    to.origin_x += shift(rng) * from.resolution;
    to.origin_y += shift(rng) * from.resolution;
    to.width = 5 + std::abs(shift(rng));
    to.height = 5 + std::abs(shift(rng));
    const auto out = ResampleWorldFixed(cells, from, to, 77);
    for (int j = 0; j < to.height; ++j) {
      for (int i = 0; i < to.width; ++i) {
        const Cell src = from.WorldToCellUnchecked(to.CellCenterX(i), to.CellCenterY(j));
        const std::uint8_t want = from.Contains(src) ? cells[from.Index(src)] : 77;
        ASSERT_EQ(out[to.Index(Cell{i, j})], want) << trial << " " << i << " " << j;
      }
    }
  }
}

TEST(TraceLine, EndpointsConnectivityAndLength) {
  std::mt19937_64 rng(2);
  std::uniform_int_distribution<int> v(-30, 30);
  for (int trial = 0; trial < 500; ++trial) {
    const Cell a{v(rng), v(rng)};
    const Cell b{v(rng), v(rng)};
    std::vector<Cell> line;
    TraceLine(a, b, [&](const Cell& c) { line.push_back(c); });
    ASSERT_EQ(line.front(), a);
    ASSERT_EQ(line.back(), b);
    ASSERT_EQ(line.size(), static_cast<std::size_t>(std::max(std::abs(b.i - a.i), std::abs(b.j - a.j)) + 1));
    for (std::size_t k = 1; k < line.size(); ++k) {
      ASSERT_LE(std::abs(line[k].i - line[k - 1].i), 1);
      ASSERT_LE(std::abs(line[k].j - line[k - 1].j), 1);
    }
    // Every cell lies within half a cell of the true segment (perpendicular distance).
    const double dx = b.i - a.i, dy = b.j - a.j, len = std::hypot(dx, dy);
    for (const Cell& c : line) {
      if (len > 0) {
        EXPECT_LE(std::fabs((c.i - a.i) * dy - (c.j - a.j) * dx) / len, 0.7072);
      }
    }
  }
}

}  // namespace
}  // namespace bipednav::mapping
