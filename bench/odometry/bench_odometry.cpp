// Milliseconds per sweep of the LOAM stages (features, scan-to-scan odometry incl. de-skew,
// scan-to-map mapping incl. map update) on full-resolution (1800-column) synthetic VLP-16 sweeps
// of the furnished 10 x 8 m room with boxes and cylinders, walked by a swaying base at 0.4 m/s.
// Sweeps are ray-cast once up front; the timed loop runs the pipeline over them in order.
#include <benchmark/benchmark.h>

#include <vector>

#include "nav/odometry/lidar_odometry.hpp"
#include "tests/odometry/scene_raycaster.hpp"

namespace {

using namespace bipednav;
using namespace bipednav::odometry;

const std::vector<LidarSweep>& Sweeps() {
  static const std::vector<LidarSweep> sweeps = [] {
    testing::WalkOptions w;
    w.start = Eigen::Vector3d(-1.0, -0.5, 0.0);
    w.yaw_rate = {{3.0, 0.0}, {6.0, 0.4}, {9.0, 0.0}};
    const auto s2b = testing::DigitSensorToBase();
    const auto traj = testing::SensorTrajectory(testing::WalkingBaseTrajectory(w), s2b);
    const auto scene = testing::Scene::FurnishedRoom();
    std::vector<LidarSweep> out;
    for (int k = 0; k < 60; ++k) {
      testing::SweepOptions o;
      o.range_noise_sigma = 0.01;
      o.seed = static_cast<std::uint64_t>(k);
      out.push_back(testing::CastSweep(scene, traj, 0.1 * k, o));
      out.back().sensor_to_base = s2b;
    }
    return out;
  }();
  return sweeps;
}

// stage: 0 features, 1 odometry, 2 mapping, 3 whole pipeline.
void RunStage(benchmark::State& state, int stage, int mapping_interval) {
  const auto& sweeps = Sweeps();
  LidarOdometryConfig cfg;
  cfg.mapping_interval = mapping_interval;
  auto odo = LidarOdometry::Create(cfg);
  std::size_t k = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    if (k == sweeps.size()) {
      state.PauseTiming();
      odo = LidarOdometry::Create(cfg);
      k = 0;
      state.ResumeTiming();
    }
    const LidarSweep& sweep = sweeps[k++];
    points += sweep.points.size();
    if (stage == 3) {
      benchmark::DoNotOptimize(odo->Process(sweep));
      continue;
    }
    if (stage != 0) state.PauseTiming();
    SweepFeatures f = odo->ExtractFeatures(sweep);
    if (stage == 0) state.PauseTiming();
    if (stage == 1) state.ResumeTiming();
    odo->Odometry(&f);
    if (stage == 1) state.PauseTiming();
    if (stage == 2) state.ResumeTiming();
    benchmark::DoNotOptimize(odo->Mapping(&f));
    if (stage != 2) state.ResumeTiming();
  }
  state.counters["points_per_sweep"] = static_cast<double>(points) / static_cast<double>(state.iterations());
}

void BM_Features(benchmark::State& s) { RunStage(s, 0, 2); }
void BM_Odometry(benchmark::State& s) { RunStage(s, 1, 2); }
void BM_MappingEvery3rd(benchmark::State& s) { RunStage(s, 2, 3); }
void BM_MappingEverySweep(benchmark::State& s) { RunStage(s, 2, 1); }
void BM_PipelineMappingEvery3rd(benchmark::State& s) { RunStage(s, 3, 3); }
void BM_PipelineMappingEverySweep(benchmark::State& s) { RunStage(s, 3, 1); }

BENCHMARK(BM_Features)->Unit(benchmark::kMillisecond)->Iterations(120);
BENCHMARK(BM_Odometry)->Unit(benchmark::kMillisecond)->Iterations(120);
BENCHMARK(BM_MappingEvery3rd)->Unit(benchmark::kMillisecond)->Iterations(120);
BENCHMARK(BM_MappingEverySweep)->Unit(benchmark::kMillisecond)->Iterations(120);
BENCHMARK(BM_PipelineMappingEvery3rd)->Unit(benchmark::kMillisecond)->Iterations(120);
BENCHMARK(BM_PipelineMappingEverySweep)->Unit(benchmark::kMillisecond)->Iterations(120);

}  // namespace

BENCHMARK_MAIN();
