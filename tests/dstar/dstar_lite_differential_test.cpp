// Differential test: on seeded random grids with random sequences of cost changes, start moves
// and map growth, every D* Lite plan costs exactly what a plain Dijkstra from scratch finds, and
// every returned path is a valid 8-connected path whose move costs sum to the reported cost.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <random>
#include <tuple>

#include "nav/planning/dstar/dstar_lite.hpp"
#include "tests/dstar/reference_grid.hpp"

namespace bipednav::planning {
namespace {

using testing::DijkstraCost;
using testing::RandomGrid;
using testing::RefCostModel;
using testing::ValidatePath;

struct Variant {
  std::uint8_t lethal_threshold;
  bool unknown_is_free;
  double weight;
};

void PrintTo(const Variant& v, std::ostream* os) {
  *os << "{lethal_threshold " << int{v.lethal_threshold} << ", unknown_is_free " << v.unknown_is_free
      << ", weight " << v.weight << "}";
}

class DStarLiteDifferential : public ::testing::TestWithParam<std::tuple<int, Variant>> {};

std::uint8_t RandomCost(std::mt19937_64& rng) {
  static const std::uint8_t kChoices[] = {0, 0, 254, 254, 253, 255, 60, 128, 200, 252};
  return kChoices[std::uniform_int_distribution<int>(0, 9)(rng)];
}

// Grows the map by random margins, keeping the world position of every old cell.
CostGrid Grow(const CostGrid& m, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> margin(0, 6);
  const int left = margin(rng), right = margin(rng), down = margin(rng), up = margin(rng);
  GridGeometry g = m.geometry;
  g.origin_x -= left * g.resolution;
  g.origin_y -= down * g.resolution;
  g.width += left + right;
  g.height += down + up;
  CostGrid grown(g, 0);
  for (int j = 0; j < m.geometry.height; ++j) {
    for (int i = 0; i < m.geometry.width; ++i) grown.At(Cell{i + left, j + down}) = m.At(Cell{i, j});
  }
  return grown;
}

TEST_P(DStarLiteDifferential, MatchesDijkstraThroughChangesAndMoves) {
  const int seed = std::get<0>(GetParam());
  const Variant var = std::get<1>(GetParam());
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  std::uniform_int_distribution<int> dim(12, 45);
  CostGrid map = RandomGrid(rng, dim(rng), dim(rng), 0.12 + 0.05 * (seed % 4));

  DStarLiteConfig cfg;
  cfg.cost.lethal_threshold = var.lethal_threshold;
  cfg.cost.unknown_is_free = var.unknown_is_free;
  cfg.cost.cost_travel_multiplier = var.weight;
  cfg.max_snap_distance = 0.25;
  auto planner = DStarLite::Create(cfg);
  ASSERT_TRUE(planner.ok()) << planner.error();
  const RefCostModel ref{var.lethal_threshold, var.unknown_is_free, var.weight};

  auto random_point = [&](const CostGrid& m) {
    std::uniform_real_distribution<double> x(m.geometry.origin_x, m.geometry.origin_x + m.geometry.width * 0.1 - 1e-6);
    std::uniform_real_distribution<double> y(m.geometry.origin_y, m.geometry.origin_y + m.geometry.height * 0.1 - 1e-6);
    return std::make_pair(x(rng), y(rng));
  };
  planner->SetMap(map);
  const auto goal = random_point(map);
  auto start = random_point(map);
  planner->SetGoal(goal.first, goal.second);
  planner->SetStart(start.first, start.second);

  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked_paths = 0;
  for (int step = 0; step < 40; ++step) {
    const PlanResult r = planner->ComputePlan();
    if (r.status == PlanStatus::kOk || r.status == PlanStatus::kNoPath) {
      const double truth = DijkstraCost(map, ref, r.start_cell, r.goal_cell);
      if (r.status == PlanStatus::kNoPath) {
        EXPECT_FALSE(std::isfinite(truth)) << "step " << step << ": D* Lite says no path, Dijkstra " << truth;
      } else {
        ASSERT_TRUE(std::isfinite(truth)) << "step " << step;
        EXPECT_NEAR(r.cost, truth, 1e-9 * truth) << "step " << step;
        EXPECT_EQ(ValidatePath(map, ref, r.cells, r.start_cell, r.goal_cell, r.cost), "") << "step " << step;
        ASSERT_EQ(r.waypoints.size(), r.cells.size());
        ++checked_paths;
      }
    } else {
      EXPECT_TRUE(r.status == PlanStatus::kStartBlocked || r.status == PlanStatus::kGoalBlocked)
          << ToString(r.status);
    }

    // Move the start: mostly a few cells along the current path, sometimes anywhere.
    if (r.ok() && u(rng) < 0.7) {
      const std::size_t k = std::min<std::size_t>(r.cells.size() - 1, 1 + rng() % 4);
      start = {map.geometry.CellCenterX(r.cells[k].i), map.geometry.CellCenterY(r.cells[k].j)};
    } else if (u(rng) < 0.3) {
      start = random_point(map);
    }
    planner->SetStart(start.first, start.second);

    MapChange change;
    if (u(rng) < 0.06) {  // the map grows beyond its bounds
      change.geometry_changed = true;
      change.old_geometry = map.geometry;
      map = Grow(map, rng);
    }
    // A few local clusters of cost changes, sometimes on the current path; plus a listed cell
    // whose cost did not change (consumers must tolerate it).
    const int clusters = 1 + static_cast<int>(rng() % 3);
    for (int c = 0; c < clusters; ++c) {
      Cell centre{static_cast<int>(rng() % map.geometry.width), static_cast<int>(rng() % map.geometry.height)};
      if (r.ok() && u(rng) < 0.5 && !change.geometry_changed) centre = r.cells[rng() % r.cells.size()];
      const int radius = static_cast<int>(rng() % 2);
      const std::uint8_t value = RandomCost(rng);
      for (int dj = -radius; dj <= radius; ++dj) {
        for (int di = -radius; di <= radius; ++di) {
          const Cell q{centre.i + di, centre.j + dj};
          if (!map.geometry.Contains(q)) continue;
          map.At(q) = u(rng) < 0.8 ? value : RandomCost(rng);
          change.changed_cells.push_back(q);
        }
      }
    }
    change.changed_cells.push_back(Cell{0, 0});
    planner->ApplyMapChange(map, change);
  }
  EXPECT_GT(checked_paths, 0);
}

INSTANTIATE_TEST_SUITE_P(
    RandomGrids, DStarLiteDifferential,
    ::testing::Combine(::testing::Range(1, 13),
                       ::testing::Values(Variant{253, true, 2.0}, Variant{253, true, 0.0},
                                         Variant{254, false, 1.0}, Variant{200, true, 5.0})));

}  // namespace
}  // namespace bipednav::planning
