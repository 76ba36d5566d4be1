#include "bench/dstar/replay_sequence.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "bench/dstar/astar.hpp"

namespace bipednav::bench {
namespace {

struct Disc {
  double x, y, r;  // world, m
};

constexpr double kInscribedRadius = 0.25;  // m, about Digit's half width
constexpr double kInflationRadius = 0.6;   // m
constexpr double kCostScaling = 5.0;       // 1/m

std::uint8_t DiscCost(const Disc& d, double x, double y) {
  const double dist = std::hypot(x - d.x, y - d.y) - d.r;  // distance to the disc's edge
  if (dist <= 0.0) return 254;
  if (dist <= kInscribedRadius) return 253;
  if (dist > kInflationRadius) return 0;
  return static_cast<std::uint8_t>(252.0 * std::exp(-kCostScaling * (dist - kInscribedRadius)));
}

// Recomputes the cells of [lo, hi] (inclusive, clipped) from all discs.
void RenderWindow(CostGrid* map, const std::vector<Disc>& discs, Cell lo, Cell hi) {
  const GridGeometry& g = map->geometry;
  lo = Cell{std::max(lo.i, 0), std::max(lo.j, 0)};
  hi = Cell{std::min(hi.i, g.width - 1), std::min(hi.j, g.height - 1)};
  for (int j = lo.j; j <= hi.j; ++j) {
    for (int i = lo.i; i <= hi.i; ++i) map->At(Cell{i, j}) = 0;
  }
  const double reach = kInflationRadius + g.resolution;
  for (const Disc& d : discs) {
    const Cell a = g.WorldToCellUnchecked(d.x - d.r - reach, d.y - d.r - reach);
    const Cell b = g.WorldToCellUnchecked(d.x + d.r + reach, d.y + d.r + reach);
    for (int j = std::max(a.j, lo.j); j <= std::min(b.j, hi.j); ++j) {
      for (int i = std::max(a.i, lo.i); i <= std::min(b.i, hi.i); ++i) {
        std::uint8_t& c = map->At(Cell{i, j});
        c = std::max(c, DiscCost(d, g.CellCenterX(i), g.CellCenterY(j)));
      }
    }
  }
}

// Re-renders the window around disc `d` and records every changed cell into `step`.
void ApplyDiscChange(CostGrid* map, const std::vector<Disc>& discs, const Disc& d, ReplayStep* step) {
  const GridGeometry& g = map->geometry;
  const double reach = d.r + kInflationRadius + g.resolution;
  const Cell lo = g.WorldToCellUnchecked(d.x - reach, d.y - reach);
  const Cell hi = g.WorldToCellUnchecked(d.x + reach, d.y + reach);
  const CostGrid before = *map;
  RenderWindow(map, discs, lo, hi);
  for (int j = std::max(lo.j, 0); j <= std::min(hi.j, g.height - 1); ++j) {
    for (int i = std::max(lo.i, 0); i <= std::min(hi.i, g.width - 1); ++i) {
      const Cell c{i, j};
      if (map->At(c) != before.At(c)) step->changes.emplace_back(c, map->At(c));
    }
  }
}

GridGeometry Geometry(int w, int h) {
  GridGeometry g;
  g.resolution = 0.1;
  g.width = w;
  g.height = h;
  return g;
}

AStar MakeAStar() { return AStar(*planning::TraversalCostModel::Create(planning::TraversalCostConfig{})); }

}  // namespace

ReplaySequence MakeRandomSequence(int size, int steps, int advance, double on_path_fraction, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  ReplaySequence seq;
  seq.name = "random" + std::to_string(size) + (on_path_fraction >= 1.0 ? "_onpath" : "_mixed");
  const GridGeometry g = Geometry(size, size);
  const double extent = size * g.resolution;
  std::uniform_real_distribution<double> pos(0.0, extent), rad(0.1, 0.5);
  std::vector<Disc> discs;
  const int count = size * size / 400;  // ~ one disc per 2 m x 2 m
  seq.start_x = seq.start_y = 0.05 * extent;
  seq.goal_x = seq.goal_y = 0.95 * extent;
  for (int k = 0; k < count; ++k) {
    const Disc d{pos(rng), pos(rng), rad(rng)};
    // Keep start and goal clear.
    if (std::hypot(d.x - seq.start_x, d.y - seq.start_y) < 1.5 || std::hypot(d.x - seq.goal_x, d.y - seq.goal_y) < 1.5) continue;
    discs.push_back(d);
  }
  CostGrid map(g, 0);
  RenderWindow(&map, discs, Cell{0, 0}, Cell{size - 1, size - 1});
  seq.initial = map;

  AStar astar = MakeAStar();
  std::vector<std::size_t> added;  // indices into discs of obstacles the sequence added
  double x = seq.start_x, y = seq.start_y;
  const Cell goal = g.WorldToCellUnchecked(seq.goal_x, seq.goal_y);
  for (int s = 0; s < steps; ++s) {
    const AStarResult r = astar.Plan(map, g.WorldToCellUnchecked(x, y), goal);
    if (!r.found || r.path.size() < static_cast<std::size_t>(advance + 25)) break;
    const Cell now = r.path[static_cast<std::size_t>(advance)];
    x = g.CellCenterX(now.i);
    y = g.CellCenterY(now.j);
    ReplayStep step;
    step.start_x = x;
    step.start_y = y;
    if (!added.empty() && rng() % 4 == 0) {  // a previously seen obstacle vanishes
      const std::size_t k = added.back();
      added.pop_back();
      const Disc gone = discs[k];
      discs.erase(discs.begin() + static_cast<long>(k));
      ApplyDiscChange(&map, discs, gone, &step);
    } else {  // a small obstacle appears within sensor range: on the path 1-2 m ahead, or anywhere 1-3 m away
      Disc d{0.0, 0.0, 0.1};
      if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) < on_path_fraction) {
        const std::size_t ahead = static_cast<std::size_t>(advance) + 10 + rng() % 11;
        const Cell c = r.path[std::min(ahead, r.path.size() - 1)];
        d.x = g.CellCenterX(c.i);
        d.y = g.CellCenterY(c.j);
      } else {
        const double bearing = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
        const double range = std::uniform_real_distribution<double>(1.0, 3.0)(rng);
        d.x = std::clamp(x + range * std::cos(bearing), 0.0, extent);
        d.y = std::clamp(y + range * std::sin(bearing), 0.0, extent);
      }
      discs.push_back(d);
      added.push_back(discs.size() - 1);
      ApplyDiscChange(&map, discs, d, &step);
    }
    if (!step.changes.empty()) ++seq.changed_steps;
    seq.steps.push_back(std::move(step));
  }
  return seq;
}

ReplaySequence MakeCylinderSequence(double sensor_range) {
  ReplaySequence seq;
  seq.name = "cylinders60";
  const GridGeometry g = Geometry(60, 60);
  CostGrid map(g, 0);  // unknown space counts as free (paper); nothing seen yet
  seq.initial = map;
  seq.start_x = seq.start_y = 0.5;
  seq.goal_x = seq.goal_y = 5.5;
  std::vector<Disc> all, seen;
  for (double cx : {1.5, 3.0, 4.5}) {
    for (double cy : {1.5, 3.0, 4.5}) all.push_back(Disc{cx, cy, 0.15});
  }
  std::vector<bool> known(all.size(), false);
  AStar astar = MakeAStar();
  double x = seq.start_x, y = seq.start_y;
  const Cell goal = g.WorldToCellUnchecked(seq.goal_x, seq.goal_y);
  for (int s = 0; s < 200; ++s) {
    const AStarResult r = astar.Plan(map, g.WorldToCellUnchecked(x, y), goal);
    if (!r.found || r.path.size() < 3) break;
    x = g.CellCenterX(r.path[1].i);
    y = g.CellCenterY(r.path[1].j);
    ReplayStep step;
    step.start_x = x;
    step.start_y = y;
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (known[k] || std::hypot(all[k].x - x, all[k].y - y) > sensor_range) continue;
      known[k] = true;
      seen.push_back(all[k]);
      ApplyDiscChange(&map, seen, all[k], &step);
    }
    if (!step.changes.empty()) ++seq.changed_steps;
    seq.steps.push_back(std::move(step));
  }
  return seq;
}

}  // namespace bipednav::bench
