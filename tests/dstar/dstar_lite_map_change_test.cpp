// D* Lite under map changes: unreachable goal opened, goal turning lethal, map growth (re-anchor
// or restart) and the incremental-work property (a small local change costs far fewer
// expansions than a new search).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav/planning/dstar/cell_snap.hpp"
#include "nav/planning/dstar/dstar_lite.hpp"
#include "tests/dstar/planner_fixtures.hpp"
#include "tests/dstar/reference_grid.hpp"

namespace bipednav::planning {
namespace {

using testing::DijkstraCost;
using testing::RefCostModel;
using testing::ValidatePath;

using testing::Cx;
using testing::Cy;
using testing::FreeGrid;
using testing::MakePlanner;

TEST(DStarLiteMapChangeTest, GoalTurningLethalIsSnappedAndSearchRestarts) {
  CostGrid m = FreeGrid(30, 30);
  DStarLite p = MakePlanner(0.5);
  p.SetMap(m);
  p.SetStart(Cx(m, 2), Cy(m, 2));
  p.SetGoal(Cx(m, 20), Cy(m, 20));
  ASSERT_TRUE(p.ComputePlan().ok());
  m.At(Cell{20, 20}) = cost::kLethal;
  MapChange change;
  change.changed_cells = {Cell{20, 20}};
  p.ApplyMapChange(m, change);
  const PlanResult r = p.ComputePlan();
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.goal_snapped);
  EXPECT_TRUE(r.stats.search_restarted);
  EXPECT_NE(r.goal_cell, (Cell{20, 20}));
  EXPECT_EQ(std::abs(r.goal_cell.i - 20) + std::abs(r.goal_cell.j - 20), 1);  // a 4-neighbour
  const RefCostModel ref;
  EXPECT_NEAR(r.cost, DijkstraCost(m, ref, r.start_cell, r.goal_cell), 1e-9);
}

TEST(DStarLiteMapChangeTest, UnreachableGoalThenOpened) {
  CostGrid m = FreeGrid(30, 30);
  for (int k = 8; k <= 16; ++k) {  // a closed ring around (12, 12)
    m.At(Cell{k, 8}) = m.At(Cell{k, 16}) = m.At(Cell{8, k}) = m.At(Cell{16, k}) = cost::kLethal;
  }
  DStarLite p = MakePlanner();
  p.SetMap(m);
  p.SetStart(Cx(m, 2), Cy(m, 2));
  p.SetGoal(Cx(m, 12), Cy(m, 12));
  const PlanResult r = p.ComputePlan();
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_TRUE(r.cells.empty());
  // Repeated calls stay cheap and consistent.
  EXPECT_EQ(p.ComputePlan().status, PlanStatus::kNoPath);
  // Open a door in the ring.
  m.At(Cell{12, 16}) = cost::kFree;
  MapChange change;
  change.changed_cells = {Cell{12, 16}};
  p.ApplyMapChange(m, change);
  const PlanResult opened = p.ComputePlan();
  ASSERT_TRUE(opened.ok());
  EXPECT_FALSE(opened.stats.search_restarted);
  EXPECT_GT(opened.stats.vertex_updates, 0u);
  const RefCostModel ref;
  EXPECT_NEAR(opened.cost, DijkstraCost(m, ref, opened.start_cell, opened.goal_cell), 1e-9);
  EXPECT_EQ(ValidatePath(m, ref, opened.cells, opened.start_cell, opened.goal_cell, opened.cost), "");
}

TEST(DStarLiteMapChangeTest, MapGrowthReanchorsTheSearch) {
  CostGrid m = FreeGrid(20, 20, 0.1, 0.0, 0.0);
  for (int j = 0; j < 15; ++j) m.At(Cell{10, j}) = cost::kLethal;
  DStarLite p = MakePlanner();
  p.SetMap(m);
  p.SetStart(0.25, 0.25);
  p.SetGoal(1.85, 0.25);
  const PlanResult before = p.ComputePlan();
  ASSERT_TRUE(before.ok());
  // The map grows by 10 cells on every side; the wall now also spans the old top edge, and the
  // new bottom area offers a shorter way around.
  CostGrid grown = FreeGrid(40, 40, 0.1, -1.0, -1.0);
  for (int j = 0; j < 20; ++j) {
    for (int i = 0; i < 20; ++i) grown.At(Cell{i + 10, j + 10}) = m.At(Cell{i, j});
  }
  for (int j = 25; j < 40; ++j) grown.At(Cell{20, j}) = cost::kLethal;
  MapChange change;
  change.geometry_changed = true;
  change.old_geometry = m.geometry;
  p.ApplyMapChange(grown, change);
  const PlanResult after = p.ComputePlan();
  ASSERT_TRUE(after.ok()) << ToString(after.status);
  EXPECT_TRUE(after.stats.geometry_changed);
  EXPECT_FALSE(after.stats.search_restarted);  // re-anchored, not restarted
  EXPECT_EQ(after.start_cell, (Cell{12, 12}));
  EXPECT_EQ(after.goal_cell, (Cell{28, 12}));
  const RefCostModel ref;
  EXPECT_NEAR(after.cost, DijkstraCost(grown, ref, after.start_cell, after.goal_cell), 1e-9);
  EXPECT_EQ(ValidatePath(grown, ref, after.cells, after.start_cell, after.goal_cell, after.cost), "");
  EXPECT_LT(after.cost, before.cost);
  EXPECT_NEAR(after.waypoints.front().x(), 0.25, 1e-12);
  EXPECT_NEAR(after.waypoints.back().x(), 1.85, 1e-12);
}

TEST(DStarLiteMapChangeTest, GeometryThatDoesNotEmbedRestartsTheSearch) {
  CostGrid m = FreeGrid(20, 20, 0.1, 0.0, 0.0);
  DStarLite p = MakePlanner();
  p.SetMap(m);
  p.SetStart(0.25, 0.25);
  p.SetGoal(1.85, 1.25);
  ASSERT_TRUE(p.ComputePlan().ok());
  const RefCostModel ref;
  // Shifted by half a cell (cell borders no longer coincide), then a rolling window that drops
  // the left columns: both restart; the results stay optimal on the new map.
  for (const CostGrid& next : {FreeGrid(30, 30, 0.1, -0.05, -0.05), FreeGrid(25, 25, 0.1, 0.15, 0.05)}) {
    CostGrid moved = next;
    moved.At(Cell{10, 5}) = cost::kLethal;
    MapChange change;
    change.geometry_changed = true;
    p.ApplyMapChange(moved, change);
    p.SetStart(0.45, 0.45);
    const PlanResult r = p.ComputePlan();
    ASSERT_TRUE(r.ok()) << ToString(r.status);
    EXPECT_TRUE(r.stats.geometry_changed);
    EXPECT_TRUE(r.stats.search_restarted);
    EXPECT_NEAR(r.cost, DijkstraCost(moved, ref, r.start_cell, r.goal_cell), 1e-9);
  }
}

TEST(DStarLiteMapChangeTest, MapGrowthWithIncompleteReportStillRepairsEveryChangedCell) {
  std::mt19937_64 rng(5);
  CostGrid m = testing::RandomGrid(rng, 40, 40, 0.1);
  DStarLite p = MakePlanner();
  p.SetMap(m);
  p.SetStart(Cx(m, 3), Cy(m, 3));
  p.SetGoal(Cx(m, 36), Cy(m, 36));
  p.ComputePlan();
  // Grow by 5 cells left/bottom and 7 right/top and also change old cells, listing none of them.
  GridGeometry g = m.geometry;
  g.origin_x -= 0.5;
  g.origin_y -= 0.5;
  g.width += 12;
  g.height += 12;
  CostGrid grown(g, cost::kFree);
  for (int j = 0; j < 40; ++j) {
    for (int i = 0; i < 40; ++i) grown.At(Cell{i + 5, j + 5}) = m.At(Cell{i, j});
  }
  for (int k = 0; k < 60; ++k) grown.At(Cell{5 + static_cast<int>(rng() % 40), 5 + static_cast<int>(rng() % 40)}) = cost::kLethal;
  MapChange change;
  change.geometry_changed = true;
  change.old_geometry = m.geometry;
  p.ApplyMapChange(grown, change);
  const PlanResult r = p.ComputePlan();
  const RefCostModel ref;
  EXPECT_FALSE(r.stats.search_restarted);
  if (r.ok()) {
    EXPECT_NEAR(r.cost, DijkstraCost(grown, ref, r.start_cell, r.goal_cell), 1e-9);
    EXPECT_EQ(ValidatePath(grown, ref, r.cells, r.start_cell, r.goal_cell, r.cost), "");
  } else {
    EXPECT_EQ(r.status, PlanStatus::kNoPath);
    EXPECT_FALSE(std::isfinite(DijkstraCost(grown, ref, r.start_cell, r.goal_cell)));
  }
}

TEST(DStarLiteMapChangeTest, SmallLocalChangeExpandsFarFewerVerticesThanFreshSearch) {
  std::mt19937_64 rng(42);
  CostGrid m = testing::RandomGrid(rng, 200, 200, 0.08);
  const RefCostModel ref;
  DStarLite p = MakePlanner();
  p.SetMap(m);
  const double sx = Cx(m, 20), sy = Cy(m, 100), gx = Cx(m, 180), gy = Cy(m, 100);
  p.SetStart(sx, sy);
  p.SetGoal(gx, gy);
  PlanResult r = p.ComputePlan();
  ASSERT_TRUE(r.ok()) << ToString(r.status);
  std::size_t repair_total = 0, fresh_total = 0;
  for (int step = 0; step < 5; ++step) {
    // The robot advances 4 cells, then discovers a 3x3 obstacle on its path 10 cells ahead.
    const Cell now = r.cells[std::min<std::size_t>(4, r.cells.size() - 1)];
    const Cell hit = r.cells[std::min<std::size_t>(14, r.cells.size() - 1)];
    MapChange change;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const Cell q{hit.i + di, hit.j + dj};
        m.At(q) = cost::kLethal;
        change.changed_cells.push_back(q);
      }
    }
    p.SetStart(Cx(m, now.i), Cy(m, now.j));
    p.ApplyMapChange(m, change);
    r = p.ComputePlan();
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r.stats.search_restarted);
    EXPECT_NEAR(r.cost, DijkstraCost(m, ref, r.start_cell, r.goal_cell), 1e-9 * r.cost);

    DStarLite fresh = MakePlanner();
    fresh.SetMap(m);
    fresh.SetStart(Cx(m, now.i), Cy(m, now.j));
    fresh.SetGoal(gx, gy);
    const PlanResult f = fresh.ComputePlan();
    ASSERT_TRUE(f.ok());
    EXPECT_NEAR(f.cost, r.cost, 1e-9 * r.cost);
    EXPECT_LT(r.stats.expansions * 5, f.stats.expansions) << "step " << step;
    repair_total += r.stats.expansions;
    fresh_total += f.stats.expansions;
  }
  EXPECT_LT(repair_total * 5, fresh_total);
}

}  // namespace
}  // namespace bipednav::planning
