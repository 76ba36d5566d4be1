// Clearing movers and a pacer's track from a copy of the costmap (nav/navigator/mover_mask.hpp),
// cell by cell against the geometry of each cell's centre computed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "nav/common/cost_values.hpp"
#include "nav/navigator/mover_mask.hpp"

namespace bipednav::nav {
namespace {

constexpr double kResolution = 0.05;

// 10 m x 3 m of cells of one cost (every cell marked: what is cleared is then visible everywhere).
CostGrid Uniform(std::uint8_t value = cost::kLethal) {
  GridGeometry g;
  g.resolution = kResolution;
  g.width = static_cast<int>(std::lround(10.0 / kResolution));
  g.height = static_cast<int>(std::lround(3.0 / kResolution));
  return CostGrid(g, value);
}

TEST(MoverMask, ClearTrackClearsABandWithFlatEndsAndKeepsTheRest) {
  const Eigen::Vector2d a(5.0, 0.5), b(5.0, 2.0);
  const double radius = 0.3, footprint = 0.3;
  const MoverMaskConfig mask;  // margin 0.15
  // Lethal cells (the pacer's marks) within radius + margin of the line; inscribed ones (their
  // halo) within radius + margin + footprint.
  for (const std::uint8_t value : {cost::kLethal, cost::kInscribed}) {
    CostGrid grid = Uniform(value);
    ClearTrack(grid, a, b, radius, footprint, mask);
    const double half_width = radius + mask.margin + (value == cost::kInscribed ? footprint : 0.0);
    int cleared = 0;
    for (int j = 0; j < grid.geometry.height; ++j) {
      for (int i = 0; i < grid.geometry.width; ++i) {
        const double x = grid.geometry.CellCenterX(i), y = grid.geometry.CellCenterY(j);
        // Inside: within half_width of the line x = 5 and within radius beyond a or b.
        const bool inside = std::abs(x - 5.0) <= half_width && y >= 0.5 - radius && y <= 2.0 + radius;
        EXPECT_EQ(grid.At(Cell{i, j}), inside ? cost::kFree : value) << "cell (" << x << ", " << y << ")";
        cleared += inside ? 1 : 0;
      }
    }
    EXPECT_GT(cleared, 0);
    // Flat ends: straight on beyond b, a cell past radius is kept (where a wall's marks begin),
    // one just short of it is cleared.
    EXPECT_EQ(grid.At(*grid.geometry.WorldToCell(5.0, 2.42)), value);
    EXPECT_EQ(grid.At(*grid.geometry.WorldToCell(5.02, 2.28)), cost::kFree);
  }
}

TEST(MoverMask, ClearTrackLeavesInflationBelowInscribedAndIgnoresADegenerateTrack) {
  GridGeometry g;
  g.resolution = kResolution;
  g.width = g.height = 40;
  CostGrid grid(g, 100);  // inflated, below inscribed
  ClearTrack(grid, Eigen::Vector2d(1.0, 0.2), Eigen::Vector2d(1.0, 1.8), 0.25, 0.3, MoverMaskConfig{});
  for (std::uint8_t v : grid.cells) EXPECT_EQ(v, 100);
  CostGrid lethal(g, cost::kLethal);
  ClearTrack(lethal, Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(1.0, 1.0), 0.25, 0.3, MoverMaskConfig{});
  for (std::uint8_t v : lethal.cells) EXPECT_EQ(v, cost::kLethal);
}

TEST(MoverMask, ClearMoversClearsTheCapsuleOfTheRecentTrack) {
  CostGrid grid = Uniform();
  const planning::Mover m{1, Eigen::Vector2d(5.0, 1.5), Eigen::Vector2d(0.0, 0.6), 0.25, 0.25};
  const MoverMaskConfig mask;  // margin 0.15, trail 0.5 s: the tail at (5, 1.2)
  ClearMovers(grid, {m}, mask);
  const Eigen::Vector2d head = m.position, tail = m.position - mask.trail * m.velocity;
  for (int j = 0; j < grid.geometry.height; ++j) {
    for (int i = 0; i < grid.geometry.width; ++i) {
      const Eigen::Vector2d p(grid.geometry.CellCenterX(i), grid.geometry.CellCenterY(j));
      const double t = std::clamp((p - tail).dot(head - tail) / (head - tail).squaredNorm(), 0.0, 1.0);
      const bool inside = (p - (tail + t * (head - tail))).norm() <= m.radius + mask.margin;
      EXPECT_EQ(grid.At(Cell{i, j}), inside ? cost::kFree : cost::kLethal);
    }
  }
}

}  // namespace
}  // namespace bipednav::nav
