// Global map: 2-state costs, growth that keeps old cells, exact MapChange (brute-force diff).
#include <gtest/gtest.h>

#include <random>

#include "nav/mapping/global_map.hpp"
#include "tests/mapping/reference.hpp"

namespace bipednav::mapping {
namespace {

Observation Obs(double ox, double oy, std::vector<Eigen::Vector2f> obstacles, std::vector<Eigen::Vector2f> free) {
  Observation o;
  o.origin = Eigen::Vector3f(static_cast<float>(ox), static_cast<float>(oy), 0.9f);
  for (const auto& p : obstacles) o.obstacles.emplace_back(p.x(), p.y(), 0.5f);
  for (const auto& p : free) o.free_points.emplace_back(p.x(), p.y(), 0.0f);
  return o;
}

std::uint8_t CostAt(const GlobalMap& m, double x, double y) { return m.grid().At(*m.geometry().WorldToCell(x, y)); }

TEST(GlobalMap, DefaultsAreThePapers) {
  auto m = GlobalMap::Create({}).value();
  EXPECT_DOUBLE_EQ(m.geometry().resolution, 0.1);
  EXPECT_EQ(m.geometry().width, 100);
  EXPECT_NEAR(m.geometry().origin_x, -5.0, 1e-12);
  for (auto c : m.grid().cells) ASSERT_EQ(c, cost::kFree);  // unexplored counts as free
}

// The paper's global map: two states, no inflation layer (bipednav's default inflates).
GlobalMapConfig PaperGlobalMap() {
  GlobalMapConfig c;
  c.inflate = false;
  return c;
}

TEST(GlobalMap, TwoStatesOnly) {
  auto m = GlobalMap::Create(PaperGlobalMap()).value();
  m.AddObservation(Obs(0, 0, {{1.02f, 0.52f}, {1.07f, 0.57f}, {-2.05f, 1.05f}}, {{2.5f, 0.0f}, {0.0f, -2.5f}}));
  m.Update(Pose2D{});
  int lethal = 0;
  for (auto c : m.grid().cells) {
    ASSERT_TRUE(c == cost::kFree || c == cost::kLethal);
    lethal += c == cost::kLethal;
  }
  EXPECT_EQ(lethal, 2);  // (1.02, 0.52) and (1.07, 0.57) share a 0.1 m cell
  EXPECT_EQ(CostAt(m, -2.05, 1.05), cost::kLethal);
}

TEST(GlobalMap, GrowthKeepsOldCells) {
  auto m = GlobalMap::Create(PaperGlobalMap()).value();
  m.AddObservation(Obs(0, 0, {{1.05f, 0.55f}, {-2.05f, 1.05f}, {2.05f, -2.05f}}, {}));
  m.Update(Pose2D{});
  const CostGrid before = m.grid();
  // The robot walks to (6, 4) and sees obstacles further on: the map must grow.
  m.AddObservation(Obs(6.0, 4.0, {{8.05f, 5.05f}, {6.55f, 6.05f}}, {{7.05f, 4.05f}}));
  const MapChange ch = m.Update(Pose2D{6.0, 4.0, 0.0});
  ASSERT_TRUE(ch.geometry_changed);
  EXPECT_EQ(ch.old_geometry.width, before.geometry.width);
  const GridGeometry& g = m.geometry();
  EXPECT_GE(g.origin_x + g.width * g.resolution, 8.0 + 1.0);  // room beyond the new points
  EXPECT_GE(g.origin_y + g.height * g.resolution, 6.0 + 1.0);
  EXPECT_LE(g.origin_x, before.geometry.origin_x + 1e-9);      // never shrinks
  // World-fixed: same lattice, old obstacles at their world squares, new ones marked.
  EXPECT_NEAR((g.origin_x - before.geometry.origin_x) / 0.1, std::round((g.origin_x - before.geometry.origin_x) / 0.1), 1e-9);
  EXPECT_EQ(CostAt(m, 1.05, 0.55), cost::kLethal);
  EXPECT_EQ(CostAt(m, -2.05, 1.05), cost::kLethal);
  EXPECT_EQ(CostAt(m, 2.05, -2.05), cost::kLethal);
  EXPECT_EQ(CostAt(m, 8.05, 5.05), cost::kLethal);
  EXPECT_EQ(CostAt(m, 6.55, 6.05), cost::kLethal);
  for (int j = 0; j < before.geometry.height; ++j) {
    for (int i = 0; i < before.geometry.width; ++i) {
      const double x = before.geometry.CellCenterX(i), y = before.geometry.CellCenterY(j);
      if (std::hypot(x - 6.0, y - 4.0) < 3.6) continue;  // the new observation's reach
      ASSERT_EQ(before.At(Cell{i, j}), CostAt(m, x, y));
    }
  }
  // geometry_changed: changed cells are those whose world square changed cost (new → vs free).
  EXPECT_TRUE(reference::SameCells(ch.changed_cells, reference::WorldDiff(before, m.grid(), cost::kFree)));
  EXPECT_EQ(ch.changed_cells.size(), 2u);
}

TEST(GlobalMap, MapChangeListsExactlyTheChangedCells) {
  GlobalMapConfig c = PaperGlobalMap();
  c.width = 6.0;
  c.height = 6.0;
  c.origin_x = -3.0;
  c.origin_y = -3.0;
  auto m = GlobalMap::Create(c).value();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::uniform_real_distribution<double> walk(-0.4, 0.4);
  Pose2D robot;
  bool grew = false;
  for (int k = 0; k < 40; ++k) {
    robot.x += walk(rng) + 0.1;  // drifts towards +x: the map grows now and then
    robot.y += walk(rng);
    for (int f = 0; f < 2; ++f) {
      std::vector<Eigen::Vector2f> obstacles, free;
      for (int p = 0; p < 8; ++p) obstacles.emplace_back(robot.x + u(rng), robot.y + u(rng));
      for (int p = 0; p < 40; ++p) free.emplace_back(robot.x + u(rng), robot.y + u(rng));
      m.AddObservation(Obs(robot.x, robot.y, obstacles, free));
    }
    const CostGrid before = m.grid();
    const MapChange ch = m.Update(robot);
    grew = grew || ch.geometry_changed;
    ASSERT_TRUE(reference::SameCells(ch.changed_cells, reference::WorldDiff(before, m.grid(), cost::kFree))) << k;
    const CostGrid want = reference::Compose(m.geometry(), m.obstacle_layer().states(), cost::kFree, nullptr);
    ASSERT_EQ(m.grid().cells, want.cells);
  }
  EXPECT_TRUE(grew);
}

TEST(GlobalMap, OptionalInflationAndBadConfig) {
  GlobalMapConfig c;
  c.inflate = true;
  auto m = GlobalMap::Create(c).value();
  m.AddObservation(Obs(0, 0, {{1.05f, 0.05f}}, {}));
  m.Update(Pose2D{});
  EXPECT_EQ(CostAt(m, 1.05, 0.05), cost::kLethal);
  EXPECT_EQ(CostAt(m, 1.25, 0.05), cost::kInscribed);
  EXPECT_EQ(CostAt(m, 1.45, 0.05), InflationCost(0.4, c.inflation));
  c.resolution = 0.0;
  EXPECT_FALSE(GlobalMap::Create(c).ok());
}

}  // namespace
}  // namespace bipednav::mapping
