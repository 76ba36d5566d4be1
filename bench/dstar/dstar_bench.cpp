// D* Lite repair against A* from scratch on replayed sequences of robot moves and map changes
// (replay_sequence.hpp). Each timed step is what the executive does at 5 Hz:
//   D* Lite: SetStart + ApplyMapChange + ComputePlan (path extracted);
//   A*:      one search start -> goal on the updated map (path reconstructed).
// Times are thread CPU times (reported as the manual time).
// Updating the shared costmap itself is the mapper's work and is not timed for either.
// Benchmarks:
//   BM_DStarLiteStep/<seq>, BM_AStarStep/<seq>: manual time per step, counter `expansions`/step.
//   BM_ReplayRatio/<seq>: one whole replay of both per iteration, counters with the per-step
//     means, the A*/D* Lite ratios of expansions and time, and `cost_mismatches` (must be 0).
// Sequences: 0 = random200_mixed, 1 = random200_onpath, 2 = random1000_mixed,
// 3 = random1000_onpath, 4 = cylinders60 (paper sim 1 style).
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "bench/dstar/astar.hpp"
#include "bench/dstar/replay_sequence.hpp"
#include "nav/planning/dstar/dstar_lite.hpp"

namespace bipednav::bench {
namespace {

// Thread CPU time: the benchmark machine is shared, so wall time would mostly measure other
// processes. Both planners are timed the same way.
double CpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

const ReplaySequence& Sequence(std::int64_t id) {
  static const ReplaySequence random200_mixed = MakeRandomSequence(200, 60, 3, 0.5, 1);
  static const ReplaySequence random200_onpath = MakeRandomSequence(200, 60, 3, 1.0, 1);
  static const ReplaySequence random1000_mixed = MakeRandomSequence(1000, 40, 3, 0.5, 2);
  static const ReplaySequence random1000_onpath = MakeRandomSequence(1000, 40, 3, 1.0, 2);
  static const ReplaySequence cylinders = MakeCylinderSequence(2.0);
  switch (id) {
    case 0: return random200_mixed;
    case 1: return random200_onpath;
    case 2: return random1000_mixed;
    case 3: return random1000_onpath;
    default: return cylinders;
  }
}

// Replays a sequence on one D* Lite planner and one A*, step by step.
class Replayer {
 public:
  explicit Replayer(const ReplaySequence& seq) : seq_(seq) { Reset(); }

  void Reset() {
    planner_ = std::make_unique<planning::DStarLite>(*planning::DStarLite::Create(planning::DStarLiteConfig{}));
    astar_ = std::make_unique<AStar>(planner_->cost_model());
    map_ = seq_.initial;
    planner_->SetMap(map_);
    planner_->SetGoal(seq_.goal_x, seq_.goal_y);
    planner_->SetStart(seq_.start_x, seq_.start_y);
    initial_expansions_ = planner_->ComputePlan().stats.expansions;
    next_ = 0;
  }
  bool Done() const { return next_ >= seq_.steps.size(); }
  std::size_t initial_expansions() const { return initial_expansions_; }

  /// Applies the next step's map change to the shared map; returns the change report.
  MapChange Advance() {
    const ReplayStep& s = seq_.steps[next_++];
    MapChange change;
    for (const auto& [cell, value] : s.changes) {
      map_.At(cell) = value;
      change.changed_cells.push_back(cell);
    }
    return change;
  }
  const ReplayStep& current() const { return seq_.steps[next_ - 1]; }

  planning::PlanResult DStarStep(const MapChange& change, double* seconds) {
    const double t0 = CpuNow();
    planner_->SetStart(current().start_x, current().start_y);
    planner_->ApplyMapChange(map_, change);
    planning::PlanResult r = planner_->ComputePlan();
    *seconds = CpuNow() - t0;
    return r;
  }
  AStarResult AStarStep(double* seconds) {
    const GridGeometry& g = map_.geometry;
    const double t0 = CpuNow();
    AStarResult r = astar_->Plan(map_, g.WorldToCellUnchecked(current().start_x, current().start_y),
                                 g.WorldToCellUnchecked(seq_.goal_x, seq_.goal_y));
    *seconds = CpuNow() - t0;
    return r;
  }

 private:
  const ReplaySequence& seq_;
  std::unique_ptr<planning::DStarLite> planner_;
  std::unique_ptr<AStar> astar_;
  CostGrid map_;
  std::size_t next_ = 0;
  std::size_t initial_expansions_ = 0;
};

void BM_DStarLiteStep(benchmark::State& state) {
  const ReplaySequence& seq = Sequence(state.range(0));
  Replayer rep(seq);
  double expansions = 0.0;
  for (auto _ : state) {
    if (rep.Done()) rep.Reset();
    const MapChange change = rep.Advance();
    double dt = 0.0;
    const planning::PlanResult r = rep.DStarStep(change, &dt);
    benchmark::DoNotOptimize(r.cost);
    expansions += static_cast<double>(r.stats.expansions);
    state.SetIterationTime(dt);
  }
  state.counters["expansions"] = benchmark::Counter(expansions, benchmark::Counter::kAvgIterations);
  state.SetLabel(seq.name);
}

void BM_AStarStep(benchmark::State& state) {
  const ReplaySequence& seq = Sequence(state.range(0));
  Replayer rep(seq);
  double expansions = 0.0;
  for (auto _ : state) {
    if (rep.Done()) rep.Reset();
    rep.Advance();
    double dt = 0.0;
    const AStarResult r = rep.AStarStep(&dt);
    benchmark::DoNotOptimize(r.cost);
    expansions += static_cast<double>(r.expansions);
    state.SetIterationTime(dt);
  }
  state.counters["expansions"] = benchmark::Counter(expansions, benchmark::Counter::kAvgIterations);
  state.SetLabel(seq.name);
}

// Whole replays of both planners in the same iteration; manual time = D* Lite's repair time.
void BM_ReplayRatio(benchmark::State& state) {
  const ReplaySequence& seq = Sequence(state.range(0));
  double d_exp = 0, a_exp = 0, d_time = 0, a_time = 0, d_exp_changed = 0, a_exp_changed = 0, d_time_changed = 0,
         a_time_changed = 0;
  std::size_t steps = 0, changed = 0, mismatches = 0, initial = 0;
  for (auto _ : state) {
    Replayer rep(seq);
    initial = rep.initial_expansions();
    double iteration_time = 0.0;
    while (!rep.Done()) {
      const MapChange change = rep.Advance();
      double dt = 0.0, at = 0.0;
      const planning::PlanResult d = rep.DStarStep(change, &dt);
      const AStarResult a = rep.AStarStep(&at);
      if (d.ok() != a.found || (a.found && std::abs(d.cost - a.cost) > 1e-9 * a.cost)) ++mismatches;
      d_exp += static_cast<double>(d.stats.expansions);
      a_exp += static_cast<double>(a.expansions);
      d_time += dt;
      a_time += at;
      if (!change.changed_cells.empty()) {
        d_exp_changed += static_cast<double>(d.stats.expansions);
        a_exp_changed += static_cast<double>(a.expansions);
        d_time_changed += dt;
        a_time_changed += at;
        ++changed;
      }
      iteration_time += dt;
      ++steps;
    }
    state.SetIterationTime(iteration_time);
  }
  const double n = static_cast<double>(std::max<std::size_t>(steps, 1));
  const double nc = static_cast<double>(std::max<std::size_t>(changed, 1));
  state.counters["steps_per_replay"] = static_cast<double>(seq.steps.size());
  state.counters["changed_steps_per_replay"] = static_cast<double>(seq.changed_steps);
  state.counters["dstar_initial_expansions"] = static_cast<double>(initial);
  state.counters["dstar_exp_per_step"] = d_exp / n;
  state.counters["astar_exp_per_step"] = a_exp / n;
  state.counters["dstar_us_per_step"] = 1e6 * d_time / n;
  state.counters["astar_us_per_step"] = 1e6 * a_time / n;
  state.counters["dstar_exp_per_changed_step"] = d_exp_changed / nc;
  state.counters["dstar_us_per_changed_step"] = 1e6 * d_time_changed / nc;
  state.counters["exp_ratio"] = a_exp / std::max(d_exp, 1.0);
  state.counters["time_ratio"] = a_time / std::max(d_time, 1e-12);
  state.counters["exp_ratio_changed_steps"] = a_exp_changed / std::max(d_exp_changed, 1.0);
  state.counters["time_ratio_changed_steps"] = a_time_changed / std::max(d_time_changed, 1e-12);
  state.counters["cost_mismatches"] = static_cast<double>(mismatches);
  state.SetLabel(seq.name);
}

// Fixed iteration counts (whole replays): manual time only counts the planners' steps, so the
// library's time-based iteration choice would re-run the untimed setup far too often.
BENCHMARK(BM_DStarLiteStep)->Arg(0)->Arg(1)->Iterations(600)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DStarLiteStep)->Arg(2)->Arg(3)->Iterations(120)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DStarLiteStep)->Arg(4)->Iterations(500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AStarStep)->Arg(0)->Arg(1)->Iterations(600)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AStarStep)->Arg(2)->Arg(3)->Iterations(120)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AStarStep)->Arg(4)->Iterations(500)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReplayRatio)->DenseRange(0, 4)->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bipednav::bench

BENCHMARK_MAIN();
