// Path smoothing: supercover cells against dense sampling and exact square/segment geometry;
// smoothed paths never cross blocked cells (checked by dense line sampling) and keep endpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "nav/planning/dstar/dstar_lite.hpp"
#include "nav/planning/dstar/path_smoother.hpp"
#include "nav/planning/dstar/supercover_line.hpp"
#include "tests/dstar/reference_grid.hpp"

namespace bipednav::planning {
namespace {

// Whether the closed unit square centred on cell c intersects segment a-b (cell units), by
// Liang-Barsky clipping (exact for these integer/half-integer inputs).
bool SegmentTouchesSquare(Eigen::Vector2d a, Eigen::Vector2d b, Cell c) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  const double lo[2] = {c.i - 0.5, c.j - 0.5}, hi[2] = {c.i + 0.5, c.j + 0.5};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

TEST(SupercoverTest, ExactlyTheCellsTheSegmentTouches) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const Cell a{static_cast<int>(rng() % 21) - 10, static_cast<int>(rng() % 21) - 10};
    const Cell b{static_cast<int>(rng() % 21) - 10, static_cast<int>(rng() % 21) - 10};
    std::set<std::pair<int, int>> cover;
    std::vector<Cell> order;
    ForEachSupercoverCell(a, b, [&](Cell c) {
      cover.insert({c.i, c.j});
      order.push_back(c);
      return true;
    });
    EXPECT_EQ(order.front(), a);
    EXPECT_EQ(order.back(), b);
    EXPECT_EQ(cover.size(), order.size()) << "a cell was visited twice";
    const Eigen::Vector2d pa(a.i, a.j), pb(b.i, b.j);
    for (int j = -11; j <= 11; ++j) {
      for (int i = -11; i <= 11; ++i) {
        EXPECT_EQ(cover.count({i, j}) == 1, SegmentTouchesSquare(pa, pb, Cell{i, j}))
            << "trial " << trial << " cell " << i << "," << j;
      }
    }
  }
}

// Dense sampling of every output segment: no sample may fall in a blocked cell.
std::string CrossesBlocked(const CostGrid& m, const std::vector<Eigen::Vector2d>& pts, std::uint8_t threshold) {
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double len = (pts[k] - pts[k - 1]).norm();
    // Odd sample count: a single diagonal step's midpoint (a grid corner) is never sampled.
    const int n = 2 * std::max(1, static_cast<int>(len / (m.geometry.resolution * 0.02))) + 1;
    for (int s = 0; s <= n; ++s) {
      const Eigen::Vector2d p = pts[k - 1] + (pts[k] - pts[k - 1]) * (static_cast<double>(s) / n);
      const auto c = m.geometry.WorldToCell(p.x(), p.y());
      if (!c) return "sample outside the map on segment " + std::to_string(k);
      const std::uint8_t v = m.At(*c);
      if (v != cost::kNoInformation && v >= threshold) return "segment " + std::to_string(k) + " crosses a blocked cell";
    }
  }
  return "";
}

TEST(PathSmootherTest, RejectsInvalidConfig) {
  PathSmootherConfig cfg;
  cfg.max_waypoint_spacing = -0.1;
  EXPECT_FALSE(PathSmoother::Create(cfg).ok());
  cfg = PathSmootherConfig{};
  cfg.lethal_threshold = 0;
  EXPECT_FALSE(PathSmoother::Create(cfg).ok());
}

TEST(PathSmootherTest, FreeStaircaseBecomesOneSegment) {
  GridGeometry g;
  g.width = g.height = 30;
  const CostGrid m(g, cost::kFree);
  std::vector<Cell> cells;
  for (int k = 0; k <= 10; ++k) cells.push_back(Cell{k, k / 2});
  auto s = PathSmoother::Create(PathSmootherConfig{});
  ASSERT_TRUE(s.ok());
  const auto out = s->Smooth(m, cells);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out.back().x(), g.CellCenterX(10), 1e-12);
  EXPECT_NEAR(out.back().y(), g.CellCenterY(5), 1e-12);
  EXPECT_TRUE(s->Smooth(m, {}).empty());
  EXPECT_EQ(s->Smooth(m, {Cell{3, 3}}).size(), 1u);
}

TEST(PathSmootherTest, NeverCrossesBlockedCellsAndKeepsEndpoints) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const CostGrid m = testing::RandomGrid(rng, 50, 40, 0.15);
    auto planner = DStarLite::Create(DStarLiteConfig{});
    ASSERT_TRUE(planner.ok());
    planner->SetMap(m);
    planner->SetStart(m.geometry.CellCenterX(2), m.geometry.CellCenterY(static_cast<int>(rng() % 40)));
    planner->SetGoal(m.geometry.CellCenterX(47), m.geometry.CellCenterY(static_cast<int>(rng() % 40)));
    const PlanResult r = planner->ComputePlan();
    if (!r.ok()) continue;
    for (std::uint8_t threshold : {std::uint8_t{253}, std::uint8_t{100}}) {
      for (double spacing : {0.0, 0.25}) {
        PathSmootherConfig cfg;
        cfg.lethal_threshold = threshold;
        cfg.max_waypoint_spacing = spacing;
        auto s = PathSmoother::Create(cfg);
        ASSERT_TRUE(s.ok());
        const auto out = s->Smooth(m, r.cells);
        ASSERT_GE(out.size(), 1u);
        EXPECT_NEAR((out.front() - r.waypoints.front()).norm(), 0.0, 1e-12);
        EXPECT_NEAR((out.back() - r.waypoints.back()).norm(), 0.0, 1e-12);
        if (spacing == 0.0) {
          EXPECT_LE(out.size(), r.cells.size());
        }
        for (std::size_t k = 1; k < out.size() && spacing > 0.0; ++k) {
          EXPECT_LE((out[k] - out[k - 1]).norm(), spacing + 1e-9);
        }
        // Shortcuts avoid blocked cells; only the planner's own steps through cells of cost in
        // [threshold, 253) may touch them, so check against the planner's threshold where the
        // smoother's is stricter than the path allows.
        const bool path_respects = [&] {
          for (const Cell& c : r.cells) {
            const std::uint8_t v = m.At(c);
            if (v != cost::kNoInformation && v >= threshold) return false;
          }
          return true;
        }();
        EXPECT_EQ(CrossesBlocked(m, out, path_respects ? threshold : std::uint8_t{253}), "") << "trial " << trial;
        // Shortcuts never lengthen the path.
        double len = 0.0;
        for (std::size_t k = 1; k < out.size(); ++k) len += (out[k] - out[k - 1]).norm();
        EXPECT_LE(len, r.length + 1e-9);
      }
    }
  }
}

TEST(PathSmootherTest, ShortcutDoesNotSlipPastACorner) {
  // A lethal cell touching the straight line between the centres of (0,0) and (2,2) at a corner
  // point: the supercover includes it, so the shortcut is refused.
  GridGeometry g;
  g.width = g.height = 5;
  CostGrid m(g, cost::kFree);
  m.At(Cell{1, 0}) = cost::kLethal;
  auto s = PathSmoother::Create(PathSmootherConfig{});
  ASSERT_TRUE(s.ok());
  EXPECT_FALSE(s->SegmentClear(m, Cell{0, 0}, Cell{2, 2}));
  EXPECT_TRUE(s->SegmentClear(m, Cell{0, 1}, Cell{2, 3}));
  EXPECT_FALSE(s->SegmentClear(m, Cell{0, 0}, Cell{5, 0})) << "off-map cells are blocked";
}

}  // namespace
}  // namespace bipednav::planning
