// D* Lite hard cases on fixed maps: statuses, snapping of blocked start/goal, corner cutting,
// inflation cost, unknown cells, cheap repeated calls; and the snapping search against brute force.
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

TEST(DStarLiteConfigTest, RejectsInvalidConfig) {
  DStarLiteConfig cfg;
  cfg.max_snap_distance = -1.0;
  EXPECT_FALSE(DStarLite::Create(cfg).ok());
  cfg = DStarLiteConfig{};
  cfg.cost.cost_travel_multiplier = -0.5;
  EXPECT_FALSE(DStarLite::Create(cfg).ok());
  cfg = DStarLiteConfig{};
  cfg.cost.lethal_threshold = 0;
  EXPECT_FALSE(DStarLite::Create(cfg).ok());
  EXPECT_TRUE(DStarLite::Create(DStarLiteConfig{}).ok());
}

TEST(DStarLiteCasesTest, StatusesWithoutInputs) {
  DStarLite p = MakePlanner();
  EXPECT_EQ(p.ComputePlan().status, PlanStatus::kNoMap);
  const CostGrid m = FreeGrid(10, 10);
  p.SetMap(m);
  EXPECT_EQ(p.ComputePlan().status, PlanStatus::kNoGoal);
  p.SetGoal(0.55, 0.55);
  EXPECT_EQ(p.ComputePlan().status, PlanStatus::kNoStart);
  p.SetStart(-0.2, 0.5);
  EXPECT_EQ(p.ComputePlan().status, PlanStatus::kStartOutsideMap);
  p.SetStart(0.05, 0.05);
  p.SetGoal(5.0, 0.5);
  EXPECT_EQ(p.ComputePlan().status, PlanStatus::kGoalOutsideMap);
  p.SetGoal(0.05, 0.05);  // start == goal
  const PlanResult r = p.ComputePlan();
  ASSERT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.cells.size(), 1u);
  EXPECT_DOUBLE_EQ(r.cost, 0.0);
}

TEST(DStarLiteCasesTest, StraightLineOnFreeGridAndCheapRepeat) {
  DStarLite p = MakePlanner();
  const CostGrid m = FreeGrid(30, 20);
  p.SetMap(m);
  p.SetStart(Cx(m, 2), Cy(m, 5));
  p.SetGoal(Cx(m, 22), Cy(m, 5));
  const PlanResult r = p.ComputePlan();
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.cells.size(), 21u);
  EXPECT_NEAR(r.cost, 2.0, 1e-9);  // edge costs are quantized to 2^-36 m
  EXPECT_NEAR(r.length, 2.0, 1e-12);
  EXPECT_NEAR(r.waypoints.front().x(), Cx(m, 2), 1e-12);
  EXPECT_NEAR(r.waypoints.back().x(), Cx(m, 22), 1e-12);
  EXPECT_TRUE(r.stats.search_restarted);
  // Same inputs again (even a new position inside the same cell): no work, same path.
  p.SetStart(Cx(m, 2) + 0.02, Cy(m, 5) - 0.03);
  const PlanResult again = p.ComputePlan();
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.stats.expansions, 0u);
  EXPECT_FALSE(again.stats.search_restarted);
  EXPECT_EQ(again.cells, r.cells);
  // Re-sending the goal (same cell) keeps the search; a goal in another cell restarts it.
  p.SetGoal(Cx(m, 22) + 0.01, Cy(m, 5));
  EXPECT_FALSE(p.ComputePlan().stats.search_restarted);
  p.SetGoal(Cx(m, 25), Cy(m, 8));
  const PlanResult moved = p.ComputePlan();
  EXPECT_TRUE(moved.stats.search_restarted);
  EXPECT_EQ(moved.goal_cell, (Cell{25, 8}));
}

TEST(DStarLiteCasesTest, NoCornerCuttingBetweenLethalCells) {
  DStarLite p = MakePlanner(0.5, 0.0);
  CostGrid m = FreeGrid(3, 3);
  // . X G
  // . S X     the diagonal S -> G squeezes between two lethal cells: not allowed
  // . . .
  m.At(Cell{1, 2}) = cost::kLethal;
  m.At(Cell{2, 1}) = cost::kLethal;
  p.SetMap(m);
  p.SetStart(Cx(m, 1), Cy(m, 1));
  p.SetGoal(Cx(m, 2), Cy(m, 2));
  EXPECT_EQ(p.ComputePlan().status, PlanStatus::kNoPath);
}

TEST(DStarLiteCasesTest, DiagonalNeedsBothSideCellsFree) {
  // S at (0,0), G at (1,1). One side cell lethal: the diagonal is refused (no corner cutting, a
  // stricter rule than "between two lethal cells"), the path goes around through the free side.
  for (bool one_side : {false, true}) {
    DStarLite p = MakePlanner(0.5, 0.0);
    CostGrid m = FreeGrid(2, 2);
    if (one_side) m.At(Cell{1, 0}) = cost::kInscribed;
    p.SetMap(m);
    p.SetStart(Cx(m, 0), Cy(m, 0));
    p.SetGoal(Cx(m, 1), Cy(m, 1));
    const PlanResult r = p.ComputePlan();
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.cells.size(), one_side ? 3u : 2u);
    EXPECT_NEAR(r.cost, one_side ? 0.2 : 0.1 * std::sqrt(2.0), 1e-9);
  }
}

TEST(DStarLiteCasesTest, ChangesBeforeTheFirstSearchAndUnknownCells) {
  CostGrid m = FreeGrid(20, 20, 0.1);
  DStarLite p = MakePlanner(0.5, 1.0);
  p.SetMap(m);
  // A wall of unknown cells (free by default) and a change applied before any goal exists.
  for (int j = 0; j < 19; ++j) m.At(Cell{10, j}) = cost::kNoInformation;
  MapChange change;
  for (int j = 0; j < 19; ++j) change.changed_cells.push_back(Cell{10, j});
  p.ApplyMapChange(m, change);
  p.SetStart(Cx(m, 2), Cy(m, 5));
  p.SetGoal(Cx(m, 18), Cy(m, 5));
  const PlanResult free_unknown = p.ComputePlan();
  ASSERT_TRUE(free_unknown.ok());
  EXPECT_NEAR(free_unknown.cost, 1.6, 1e-9);  // straight through the unknown cells
  DStarLiteConfig cfg;
  cfg.cost.unknown_is_free = false;
  cfg.cost.cost_travel_multiplier = 1.0;
  auto strict = DStarLite::Create(cfg);
  ASSERT_TRUE(strict.ok());
  strict->SetMap(m);
  strict->SetStart(Cx(m, 2), Cy(m, 5));
  strict->SetGoal(Cx(m, 18), Cy(m, 5));
  const PlanResult around = strict->ComputePlan();
  ASSERT_TRUE(around.ok());
  EXPECT_EQ(m.At(Cell{10, 19}), cost::kFree);
  bool through_gap = false;
  for (const Cell& c : around.cells) through_gap = through_gap || c == Cell{10, 19};
  EXPECT_TRUE(through_gap);
  EXPECT_NEAR(around.cost, DijkstraCost(m, RefCostModel{253, false, 1.0}, around.start_cell, around.goal_cell), 1e-9);
}

TEST(DStarLiteCasesTest, InflationCostKeepsPathAwayWhenItCan) {
  // A band of inflated cells on the straight line; with weight > 0 the path detours around it.
  CostGrid m = FreeGrid(30, 30);
  for (int j = 12; j < 18; ++j) m.At(Cell{15, j}) = 250;
  for (double w : {0.0, 5.0}) {
    DStarLite p = MakePlanner(0.5, w);
    p.SetMap(m);
    p.SetStart(Cx(m, 5), Cy(m, 15));
    p.SetGoal(Cx(m, 25), Cy(m, 15));
    const PlanResult r = p.ComputePlan();
    ASSERT_TRUE(r.ok());
    bool crosses_band = false;
    for (const Cell& c : r.cells) crosses_band = crosses_band || m.At(c) == 250;
    EXPECT_EQ(crosses_band, w == 0.0) << "weight " << w;
    EXPECT_NEAR(r.cost, DijkstraCost(m, RefCostModel{253, true, w}, r.start_cell, r.goal_cell), 1e-9);
  }
}

TEST(DStarLiteCasesTest, BlockedStartAndGoalSnapOrReport) {
  CostGrid m = FreeGrid(40, 40);
  for (int j = 10; j < 15; ++j) {
    for (int i = 10; i < 15; ++i) m.At(Cell{i, j}) = cost::kLethal;
  }
  const RefCostModel ref;
  auto model = TraversalCostModel::Create(TraversalCostConfig{});
  ASSERT_TRUE(model.ok());
  // Start in the block's centre (2 cells from its edge = 0.3 m to the nearest free centre).
  for (bool blocked_is_goal : {false, true}) {
    for (double snap : {0.0, 0.2, 0.35}) {
      DStarLite p = MakePlanner(snap);
      p.SetMap(m);
      const double bx = Cx(m, 12), by = Cy(m, 12);
      if (blocked_is_goal) {
        p.SetGoal(bx, by);
        p.SetStart(Cx(m, 35), Cy(m, 30));
      } else {
        p.SetStart(bx, by);
        p.SetGoal(Cx(m, 35), Cy(m, 30));
      }
      const PlanResult r = p.ComputePlan();
      if (snap < 0.3) {
        EXPECT_EQ(r.status, blocked_is_goal ? PlanStatus::kGoalBlocked : PlanStatus::kStartBlocked);
        continue;
      }
      ASSERT_TRUE(r.ok()) << ToString(r.status);
      EXPECT_EQ(blocked_is_goal ? r.goal_snapped : r.start_snapped, true);
      EXPECT_EQ(blocked_is_goal ? r.start_snapped : r.goal_snapped, false);
      const Cell snapped = blocked_is_goal ? r.goal_cell : r.start_cell;
      // Brute force: the snapped cell is a nearest traversable cell.
      double best = 1e9;
      for (int j = 0; j < 40; ++j) {
        for (int i = 0; i < 40; ++i) {
          if (ref.Free(m, Cell{i, j})) best = std::min(best, std::hypot(i - 12.0, j - 12.0));
        }
      }
      EXPECT_NEAR(std::hypot(snapped.i - 12.0, snapped.j - 12.0), best, 1e-12);
      EXPECT_TRUE(ref.Free(m, snapped));
      EXPECT_EQ(ValidatePath(m, ref, r.cells, r.start_cell, r.goal_cell, r.cost), "");
    }
  }
}

TEST(CellSnapTest, MatchesBruteForceOnRandomGrids) {
  std::mt19937_64 rng(7);
  auto model = TraversalCostModel::Create(TraversalCostConfig{});
  ASSERT_TRUE(model.ok());
  const RefCostModel ref;
  for (int trial = 0; trial < 200; ++trial) {
    const CostGrid m = testing::RandomGrid(rng, 15, 12, 0.6);
    const Cell c{static_cast<int>(rng() % 19) - 2, static_cast<int>(rng() % 16) - 2};
    const double max_d = 0.05 * static_cast<double>(rng() % 8);
    double best = 1e9;
    for (int j = 0; j < 12; ++j) {
      for (int i = 0; i < 15; ++i) {
        if (ref.Free(m, Cell{i, j})) best = std::min(best, 0.1 * std::hypot(i - c.i, j - c.j));
      }
    }
    const auto snapped = NearestTraversableCell(m, *model, c, max_d);
    if (best <= max_d + 1e-9) {
      ASSERT_TRUE(snapped.has_value()) << "trial " << trial;
      EXPECT_NEAR(0.1 * std::hypot(snapped->i - c.i, snapped->j - c.j), best, 1e-9);
      EXPECT_TRUE(ref.Free(m, *snapped));
    } else {
      EXPECT_FALSE(snapped.has_value()) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace bipednav::planning
