// Recording benchmarks (issue 16). Run from the repository root: ./build/bench/record/record_bench
//  - BM_PaperSim2Overhead: paper sim 2 (scenarios/paper_sim_dynamic.yaml) closed-loop as
//    `bipednav run` does it, once without and once with an MCAP recording at the default
//    decimation, in the same process. Counters: both wall times and their ratio (noisy on a
//    shared machine), the ratio of process CPU times (all threads), the recorder's own time as
//    a share of the rest of the loop (measured around each observer call), and the file size
//    per simulated minute.
//  - Encoders and the writer alone: a full VLP-16 sweep, the local and a 20 m x 20 m global grid,
//    and MCAP writing throughput (zstd level 1).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <random>

#include "sim/record/foxglove_messages.hpp"
#include "sim/record/mcap_sink.hpp"
#include "sim/robot/urdf_robot_description.hpp"
#include "sim/run/scenario_runner.hpp"
#include "sim/run_record/run_recorder.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/walker/standin_walker.hpp"
#include "tools/cli/parameters.hpp"

namespace bipednav::sim {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
// CPU seconds of the whole process (every thread): robust to other load on a shared machine.
double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct RunResult {
  double wall_s = 0.0;      // the whole Run() call
  double cpu_s = 0.0;       // process CPU time of the whole Run() call
  double observer_s = 0.0;  // inside the recorder
  double sim_s = 0.0;
  RunMetrics metrics;
};

RunResult RunPaperSim2(const std::string& mcap_path) {
  auto scenario = LoadScenario("scenarios/paper_sim_dynamic.yaml");
  if (!scenario) throw std::runtime_error(scenario.error());
  RunOptions options;
  auto overrides = cli::ApplyParameterOverrides(scenario->nav, scenario->sensors, scenario->source, options);
  if (!overrides) throw std::runtime_error(overrides.error());
  auto robot = LoadRobotDescription("models/digit.urdf");
  if (!robot) throw std::runtime_error(robot.error());
  options.nav = options.nav.WithFootprintRadius(robot->footprint_radius);
  options.simulation.robot_mjcf = "models/digit.xml";
  auto walker = StandInWalker::Create(options.walker, scenario->robot.start, 0.0);
  auto runner = ScenarioRunner::Create(*scenario, options, std::make_unique<StandInWalker>(std::move(*walker)));
  if (!runner) throw std::runtime_error(runner.error());
  std::unique_ptr<record::McapSink> sink;
  std::unique_ptr<RunRecorder> recorder;
  if (!mcap_path.empty()) {
    record::McapWriterConfig w;
    w.path = mcap_path;
    sink = std::move(record::McapSink::Create(w, RunChannels()).value());
    recorder = std::move(RunRecorder::Create(RunRecorderConfig{}, *scenario, {sink.get()}).value());
  }
  RunResult r;
  const auto t0 = Clock::now();
  const double c0 = ProcessCpuSeconds();
  r.metrics = (*runner)->Run([&](const StepView& v) {
    if (!recorder) return;
    const auto s0 = Clock::now();
    recorder->OnStep(v);
    r.observer_s += Seconds(Clock::now() - s0);
  });
  if (sink) {
    const auto s0 = Clock::now();
    if (!sink->Close()) throw std::runtime_error("closing the recording failed");
    r.observer_s += Seconds(Clock::now() - s0);
  }
  r.wall_s = Seconds(Clock::now() - t0);
  r.cpu_s = ProcessCpuSeconds() - c0;
  r.sim_s = r.metrics.sim_time_s;
  return r;
}

void BM_PaperSim2Overhead(benchmark::State& state) {
  const std::string path = "/tmp/bipednav_record_bench_" + std::to_string(getpid()) + ".mcap";
  RunResult base, rec;
  for (auto _ : state) {
    base = RunPaperSim2("");
    rec = RunPaperSim2(path);
  }
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  const double mb = static_cast<double>(f.tellg()) / 1e6;
  std::remove(path.c_str());
  state.counters["baseline_s"] = base.wall_s;
  state.counters["recorded_s"] = rec.wall_s;
  state.counters["wall_ratio"] = rec.wall_s / base.wall_s;
  state.counters["cpu_ratio"] = rec.cpu_s / base.cpu_s;
  state.counters["recorder_share"] = rec.observer_s / (rec.wall_s - rec.observer_s);
  state.counters["recorder_ms_per_sim_s"] = 1e3 * rec.observer_s / rec.sim_s;
  state.counters["MB_per_sim_min"] = mb / (rec.sim_s / 60.0);
  state.counters["same_outcome"] = base.metrics.outcome == rec.metrics.outcome && base.metrics.sim_time_s == rec.metrics.sim_time_s;
}
BENCHMARK(BM_PaperSim2Overhead)->Unit(benchmark::kSecond)->Iterations(1);

LidarSweep FakeSweep() {
  LidarSweep s;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  for (int i = 0; i < 28800; ++i) s.points.push_back(LidarPoint{Eigen::Vector3f(u(rng), u(rng), u(rng)), static_cast<std::uint16_t>(i % 16), 0.0f});
  return s;
}

CostGrid FakeGrid(int cells) {
  GridGeometry g;
  g.width = g.height = cells;
  CostGrid grid(g, 0);
  std::mt19937_64 rng(2);
  for (auto& c : grid.cells) c = rng() % 10 == 0 ? 254 : (rng() % 3 == 0 ? 255 : 0);
  return grid;
}

void BM_EncodeLidarSweep(benchmark::State& state) {
  const LidarSweep s = FakeSweep();
  for (auto _ : state) benchmark::DoNotOptimize(record::LidarCloudJson(s, "lidar", 1));
}
BENCHMARK(BM_EncodeLidarSweep)->Unit(benchmark::kMillisecond);

void BM_EncodeGrid(benchmark::State& state) {
  const CostGrid grid = FakeGrid(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(record::GridJson(1.0, "odom", grid, 0.0));
}
BENCHMARK(BM_EncodeGrid)->Arg(120)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_McapWriteLidar(benchmark::State& state) {
  const std::string payload = record::LidarCloudJson(FakeSweep(), "lidar", 1);
  const std::string path = "/tmp/bipednav_record_bench_w_" + std::to_string(getpid()) + ".mcap";
  record::McapWriterConfig c;
  c.path = path;
  auto w = record::McapWriter::Create(c);
  const std::uint16_t ch = *(*w)->AddChannel(*(*w)->AddSchema("foxglove.PointCloud", "jsonschema", "{}"), "/lidar", "json");
  std::uint64_t t = 0;
  for (auto _ : state) (*w)->WriteMessage(ch, t += 100000000, payload);
  (*w)->Close();
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * payload.size()));
}
BENCHMARK(BM_McapWriteLidar)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bipednav::sim

BENCHMARK_MAIN();
