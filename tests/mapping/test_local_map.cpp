// Local rolling map: window centred on the robot on the world lattice, world-fixed cells kept
// through shifts, MapChange against a world-aligned brute-force diff, inflation present.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav/mapping/local_map.hpp"
#include "tests/mapping/reference.hpp"

namespace bipednav::mapping {
namespace {

Observation Obstacle(double ox, double oy, double x, double y) {
  Observation o;
  o.origin = Eigen::Vector3f(static_cast<float>(ox), static_cast<float>(oy), 0.9f);
  o.obstacles.emplace_back(static_cast<float>(x), static_cast<float>(y), 0.5f);
  return o;
}

std::uint8_t CostAt(const LocalMap& m, double x, double y) {
  const auto c = m.geometry().WorldToCell(x, y);
  return c ? m.grid().At(*c) : 255;
}

TEST(LocalMap, DefaultsAndCentring) {
  auto m = LocalMap::Create({}).value();
  EXPECT_EQ(m.geometry().width, 120);
  EXPECT_EQ(m.geometry().height, 120);
  EXPECT_DOUBLE_EQ(m.geometry().resolution, 0.05);
  m.Update(Pose2D{1.234, -0.56, 0.3});
  const GridGeometry& g = m.geometry();
  // Origin on the lattice and the robot within a cell of the centre.
  EXPECT_NEAR(g.origin_x / 0.05, std::round(g.origin_x / 0.05), 1e-9);
  EXPECT_NEAR(g.origin_y / 0.05, std::round(g.origin_y / 0.05), 1e-9);
  EXPECT_NEAR(g.origin_x + 3.0, 1.234, 0.05);
  EXPECT_NEAR(g.origin_y + 3.0, -0.56, 0.05);
}

TEST(LocalMap, RollingKeepsWorldFixedCells) {
  LocalMapConfig c;
  c.width = 4.0;
  c.height = 3.0;
  auto m = LocalMap::Create(c).value();
  m.AddObservation(Obstacle(0.0, 0.0, 1.02, 0.52));
  m.AddObservation(Obstacle(0.0, 0.0, -1.77, -1.17));
  m.Update(Pose2D{0.0, 0.0, 0.0});
  ASSERT_EQ(CostAt(m, 1.02, 0.52), cost::kLethal);
  ASSERT_EQ(CostAt(m, -1.77, -1.17), cost::kLethal);
  const CostGrid before = m.grid();
  // Move by (0.37, 0.21): not a whole number of cells; the window shifts by (7, 4) cells.
  const MapChange ch = m.Update(Pose2D{0.37, 0.21, 0.0});
  ASSERT_TRUE(ch.geometry_changed);
  EXPECT_DOUBLE_EQ(ch.old_geometry.origin_x, before.geometry.origin_x);
  EXPECT_NEAR(m.geometry().origin_x - before.geometry.origin_x, 7 * 0.05, 1e-9);
  EXPECT_NEAR(m.geometry().origin_y - before.geometry.origin_y, 4 * 0.05, 1e-9);
  EXPECT_EQ(CostAt(m, 1.02, 0.52), cost::kLethal);           // kept at the same world square
  EXPECT_EQ(m.geometry().WorldToCell(-1.77, -1.17), std::nullopt);  // left the window
  // Every cell still in the window has the cost its world square had, except near the dropped
  // obstacle whose inflation is gone.
  int kept = 0;
  for (int j = 0; j < m.geometry().height; ++j) {
    for (int i = 0; i < m.geometry().width; ++i) {
      const double x = m.geometry().CellCenterX(i), y = m.geometry().CellCenterY(j);
      const auto b = before.geometry.WorldToCell(x, y);
      if (!b || std::hypot(x + 1.77, y + 1.17) < 0.7) continue;
      ASSERT_EQ(m.grid().At(Cell{i, j}), before.At(*b));
      ++kept;
    }
  }
  EXPECT_GT(kept, 1000);
  EXPECT_TRUE(reference::SameCells(ch.changed_cells, reference::WorldDiff(before, m.grid(), cost::kFree)));
  // Coming back: the dropped obstacle is forgotten (never observed again), the kept one stays.
  m.Update(Pose2D{0.0, 0.0, 0.0});
  EXPECT_EQ(CostAt(m, -1.77, -1.17), cost::kFree);
  EXPECT_EQ(CostAt(m, 1.02, 0.52), cost::kLethal);
}

TEST(LocalMap, RandomWalkMapChangeIsExact) {
  LocalMapConfig c;
  c.width = 3.0;
  c.height = 3.0;
  auto m = LocalMap::Create(c).value();
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> step(-0.12, 0.12), off(-1.4, 1.4);
  Pose2D robot;
  for (int k = 0; k < 40; ++k) {
    robot.x += step(rng);
    robot.y += step(rng);
    Observation o;
    o.origin = Eigen::Vector3f(static_cast<float>(robot.x), static_cast<float>(robot.y), 0.9f);
    for (int p = 0; p < 10; ++p) {
      o.obstacles.emplace_back(static_cast<float>(robot.x + off(rng)), static_cast<float>(robot.y + off(rng)), 0.5f);
    }
    for (int p = 0; p < 30; ++p) {
      o.free_points.emplace_back(static_cast<float>(robot.x + off(rng)), static_cast<float>(robot.y + off(rng)), 0.0f);
    }
    m.AddObservation(o);
    const CostGrid before = m.grid();
    const MapChange ch = m.Update(robot);
    ASSERT_TRUE(reference::SameCells(ch.changed_cells, reference::WorldDiff(before, m.grid(), cost::kFree))) << k;
    // The master always equals exhaustive inflation of the obstacle layer's states.
    const CostGrid want = reference::Compose(m.geometry(), m.obstacle_layer().states(), cost::kFree, &c.inflation);
    ASSERT_EQ(m.grid().cells, want.cells) << k;
  }
}

TEST(LocalMap, RejectsBadConfig) {
  LocalMapConfig c;
  c.width = 0.05;
  EXPECT_FALSE(LocalMap::Create(c).ok());
  c = LocalMapConfig{};
  c.inflation.cost_scaling_factor = -1.0;
  EXPECT_FALSE(LocalMap::Create(c).ok());
}

}  // namespace
}  // namespace bipednav::mapping
