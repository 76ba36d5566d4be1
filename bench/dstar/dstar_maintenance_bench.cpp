// Maintenance costs of the D* Lite planner outside map repairs (same executable as dstar_bench):
//   BM_NoChangeReplan/<size>: ComputePlan at 5 Hz with nothing changed (the cached path is returned).
//   BM_StartMoveReplan/<size>: the robot moves one cell along its path, no map change.
//   BM_MapGrowthReanchor/<size>, BM_MapGrowthRestart/<size>: the map grows by 5 m on every side
//     (new cells free); re-anchoring the search state against restarting it on the new geometry.
// Maps: random obstacle maps of size x size cells at 0.1 m (replay_sequence.hpp). Thread CPU time.
#include <benchmark/benchmark.h>
#include <time.h>

#include "bench/dstar/replay_sequence.hpp"
#include "nav/planning/dstar/dstar_lite.hpp"

namespace bipednav::bench {
namespace {

double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

const ReplaySequence& Map(std::int64_t size) {
  static const ReplaySequence m200 = MakeRandomSequence(200, 1, 3, 0.5, 7);
  static const ReplaySequence m1000 = MakeRandomSequence(1000, 1, 3, 0.5, 8);
  return size == 200 ? m200 : m1000;
}

planning::DStarLite Planned(const ReplaySequence& seq) {
  planning::DStarLite p = *planning::DStarLite::Create(planning::DStarLiteConfig{});
  p.SetMap(seq.initial);
  p.SetGoal(seq.goal_x, seq.goal_y);
  p.SetStart(seq.start_x, seq.start_y);
  p.ComputePlan();
  return p;
}

void BM_NoChangeReplan(benchmark::State& state) {
  const ReplaySequence& seq = Map(state.range(0));
  planning::DStarLite p = Planned(seq);
  for (auto _ : state) {
    p.SetStart(seq.start_x, seq.start_y);
    benchmark::DoNotOptimize(p.ComputePlan().cost);
  }
}

void BM_StartMoveReplan(benchmark::State& state) {
  const ReplaySequence& seq = Map(state.range(0));
  planning::DStarLite p = Planned(seq);
  std::vector<Eigen::Vector2d> path = p.ComputePlan().waypoints;
  std::size_t k = 0;
  double expansions = 0;
  for (auto _ : state) {
    if (++k >= path.size()) {  // back to the start of the path (itself a start move)
      k = 0;
    }
    p.SetStart(path[k].x(), path[k].y());
    const planning::PlanResult r = p.ComputePlan();
    expansions += static_cast<double>(r.stats.expansions);
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expansions"] = benchmark::Counter(expansions, benchmark::Counter::kAvgIterations);
}

CostGrid Grown(const CostGrid& m, int margin) {
  GridGeometry g = m.geometry;
  g.origin_x -= margin * g.resolution;
  g.origin_y -= margin * g.resolution;
  g.width += 2 * margin;
  g.height += 2 * margin;
  CostGrid out(g, 0);
  for (int j = 0; j < m.geometry.height; ++j) {
    for (int i = 0; i < m.geometry.width; ++i) out.At(Cell{i + margin, j + margin}) = m.At(Cell{i, j});
  }
  return out;
}

void GrowthBenchmark(benchmark::State& state, bool reanchor) {
  const ReplaySequence& seq = Map(state.range(0));
  const planning::DStarLite planned = Planned(seq);
  const CostGrid grown = Grown(seq.initial, 50);
  MapChange change;
  change.geometry_changed = true;
  change.old_geometry = seq.initial.geometry;
  double expansions = 0;
  for (auto _ : state) {
    planning::DStarLite p = planned;  // untimed copy of the planned state
    const double t0 = CpuSeconds();
    if (reanchor) {
      p.ApplyMapChange(grown, change);
    } else {
      p.SetMap(grown);
    }
    const planning::PlanResult r = p.ComputePlan();
    state.SetIterationTime(CpuSeconds() - t0);
    expansions += static_cast<double>(r.stats.expansions);
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expansions"] = benchmark::Counter(expansions, benchmark::Counter::kAvgIterations);
}

void BM_MapGrowthReanchor(benchmark::State& state) { GrowthBenchmark(state, true); }
void BM_MapGrowthRestart(benchmark::State& state) { GrowthBenchmark(state, false); }

BENCHMARK(BM_NoChangeReplan)->Arg(200)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StartMoveReplan)->Arg(200)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MapGrowthReanchor)->Arg(200)->Arg(1000)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapGrowthRestart)->Arg(200)->Arg(1000)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bipednav::bench
