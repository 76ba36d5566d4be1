// Milliseconds per sweep of the LOAM stages on full-resolution (1800-column) synthetic VLP-16
// sweeps of the furnished 10 x 8 m room with boxes and cylinders, walked by a swaying base at
// 0.4 m/s: feature extraction, Match (features + de-skew + scan-to-map registration), Insert
// (map update), and the whole per-sweep cost (Match + Insert) as the localiser runs it, seeded
// with a prior 2 cm / 0.3 deg off the truth and the true motion over the sweep (what
// proprioception provides). Sweeps are ray-cast once up front; the timed loop runs them in order.
// BM_MatchAndInsert reports the p99 of the per-sweep wall time and of this thread's CPU time
// (other load on the machine inflates the first, not the second): the budget is p99 <= 10 ms.
// The argument is LOAM's thread count (LidarOdometryConfig::threads): with 2 the process CPU per
// sweep (cpu_all_ms, both threads) shows the cost of sharing, the thread CPU the caller's part.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "nav/odometry/lidar_odometry.hpp"
#include "tests/odometry/scene_raycaster.hpp"

namespace {

using namespace bipednav;
using namespace bipednav::odometry;

double CpuMs(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}
double ThreadCpuMs() { return CpuMs(CLOCK_THREAD_CPUTIME_ID); }

struct Recorded {
  std::vector<LidarSweep> sweeps;
  std::vector<MotionPrior> priors;
  std::vector<Eigen::Isometry3d> truth;  // base at each sweep's end
};

const Recorded& Sweeps() {
  static const Recorded rec = [] {
    testing::WalkOptions w;
    w.start = Eigen::Vector3d(-1.0, -0.5, 0.0);
    w.yaw_rate = {{3.0, 0.0}, {6.0, 0.4}, {9.0, 0.0}};
    const auto s2b = testing::DigitSensorToBase();
    const auto base = testing::WalkingBaseTrajectory(w);
    const auto traj = testing::SensorTrajectory(base, s2b);
    const auto scene = testing::Scene::FurnishedRoom();
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
    offset.translation() = Eigen::Vector3d(0.02, -0.01, 0.0);
    offset.linear() = Eigen::AngleAxisd(0.005, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Recorded out;
    for (int k = 0; k < 60; ++k) {
      testing::SweepOptions o;
      o.range_noise_sigma = 0.01;
      o.seed = static_cast<std::uint64_t>(k);
      out.sweeps.push_back(testing::CastSweep(scene, traj, 0.1 * k, o));
      out.sweeps.back().sensor_to_base = s2b;
      const double start = 0.1 * k, end = start + 0.1;
      MotionPrior p;
      p.base_in_odom = base(end) * offset;
      p.base_motion = base(start).inverse() * base(end);
      out.priors.push_back(p);
      out.truth.push_back(base(end));
    }
    return out;
  }();
  return rec;
}

// stage: 0 features, 1 match, 2 insert, 3 match + insert.
void RunStage(benchmark::State& state, int stage) {
  const Recorded& rec = Sweeps();
  LidarOdometryConfig config;
  config.map.min_age = 0.0;  // the recorded walk is short: match its map at once
  config.threads = static_cast<int>(state.range(0));
  ParallelFor pool(config.threads);
  const auto extractor = FeatureExtractor::Create(config.features);
  const double all0 = CpuMs(CLOCK_PROCESS_CPUTIME_ID);
  auto odo = LidarOdometry::Create(config);
  std::size_t k = 0;
  std::vector<double> ms, cpu_ms;  // per iteration, for the p99 counters
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ThreadCpuMs();
    if (k == rec.sweeps.size()) {
      state.PauseTiming();
      odo = LidarOdometry::Create(config);
      k = 0;
      state.ResumeTiming();
    }
    const LidarSweep& sweep = rec.sweeps[k];
    if (stage == 0) {
      benchmark::DoNotOptimize(extractor->Extract(sweep, &pool));
      ++k;
      continue;
    }
    if (stage == 2) state.PauseTiming();
    const ScanMatch m = odo->Match(sweep, rec.priors[k]);
    benchmark::DoNotOptimize(m);
    if (stage == 1) state.PauseTiming();
    if (stage == 2) state.ResumeTiming();
    odo->Insert(m.registered ? m.base_in_odom : rec.truth[k]);
    if (stage == 1) state.ResumeTiming();
    ++k;
    if (stage == 3) {
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      cpu_ms.push_back(ThreadCpuMs() - c0);
    }
  }
  const auto p99 = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(0.99 * static_cast<double>(v.size() - 1))];
  };
  state.counters["cpu_all_ms"] = (CpuMs(CLOCK_PROCESS_CPUTIME_ID) - all0) / static_cast<double>(state.iterations());
  if (!ms.empty()) {
    state.counters["p99_ms"] = p99(ms);
    state.counters["p99_cpu_ms"] = p99(cpu_ms);  // this thread's CPU time: what other load cannot inflate
  }
}

void BM_Features(benchmark::State& s) { RunStage(s, 0); }
void BM_Match(benchmark::State& s) { RunStage(s, 1); }
void BM_Insert(benchmark::State& s) { RunStage(s, 2); }
void BM_MatchAndInsert(benchmark::State& s) { RunStage(s, 3); }

}  // namespace

BENCHMARK(BM_Features)->Unit(benchmark::kMillisecond)->Iterations(120)->Arg(1)->Arg(2);
BENCHMARK(BM_Match)->Unit(benchmark::kMillisecond)->Iterations(120)->Arg(1)->Arg(2);
BENCHMARK(BM_Insert)->Unit(benchmark::kMillisecond)->Iterations(120)->Arg(1)->Arg(2);
BENCHMARK(BM_MatchAndInsert)->Unit(benchmark::kMillisecond)->Iterations(120)->Arg(1)->Arg(2)->Repetitions(3)->ReportAggregatesOnly(false);

BENCHMARK_MAIN();
