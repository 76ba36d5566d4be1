// Simulator benchmarks (issue #2): rays per second of the sensor backend against a plain
// single-thread mj_ray loop over the same rays, in the same run; and the wall time one sim second
// costs with all sensors, at the default and at the native (VLP-16 0.2 deg, D430 848x480 @ 30 Hz)
// settings, in the paper_sim_static world; the ray casting alone in the closed-loop benchmark's
// forest of 10 and 600 trees. Run from the repository root.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <fstream>

#include "bench/closed_loop/forest_scenario.hpp"
#include "sim/core/simulation.hpp"
#include "sim/sensors/culled_ray_caster.hpp"
#include "sim/sensors/embree_ray_caster.hpp"
#include "sim/sensors/mujoco_ray_caster.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/walker/standin_walker.hpp"

namespace bipednav::sim {
namespace {

std::unique_ptr<Simulation> MakeSim(const SensorSuiteConfig& sensors,
                                    const std::string& path = "scenarios/paper_sim_static.yaml") {
  auto scenario = LoadScenario(path);
  if (!scenario) throw std::runtime_error(scenario.error());
  auto walker = StandInWalker::Create(StandInWalkerConfig{}, scenario->robot.start, 0.0);
  SimulationConfig c;
  c.sensors = sensors;
  auto sim = Simulation::Create(*scenario, c, std::make_unique<StandInWalker>(*walker));
  if (!sim) throw std::runtime_error(sim.error());
  return std::move(*sim);
}

std::vector<Ray> LidarRays(const Simulation& sim) {
  auto lidar = LidarSim::Create(LidarConfig{}, Eigen::Isometry3d::Identity(), 0);
  const Eigen::Isometry3d pose = sim.world().SitePose(sim.world().SiteId("lidar"));
  std::vector<Ray> rays;
  for (int c = 0; c < lidar->columns(); ++c) {
    for (int r = 0; r < 16; ++r) rays.push_back(Ray{pose.translation(), pose.linear() * lidar->BeamDirection(r, c)});
  }
  return rays;
}

std::vector<Ray> DepthRays(const Simulation& sim) {
  DepthCameraConfig cfg;
  auto cam = DepthCameraSim::Create("depth_front", cfg, Eigen::Isometry3d::Identity(), 0);
  const Eigen::Isometry3d pose = sim.world().SitePose(sim.world().SiteId("depth_front"));
  std::vector<Ray> rays;
  for (int v = 0; v < cfg.height; ++v) {
    for (int u = 0; u < cfg.width; ++u) rays.push_back(Ray{pose.translation(), pose.linear() * cam->PixelDirection(u, v)});
  }
  return rays;
}

void PlainLoop(benchmark::State& state, const Simulation& sim, const std::vector<Ray>& rays) {
  mjtByte groups[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  double sum = 0.0;
  for (auto _ : state) {
    for (const Ray& r : rays) {
      int geom = -1;
      sum += mj_ray(sim.world().model(), sim.world().data(), r.origin.data(), r.direction.data(), groups, 1, -1, &geom);
    }
  }
  benchmark::DoNotOptimize(sum);
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void Backend(benchmark::State& state, const Simulation& sim, const std::vector<Ray>& rays) {
  MujocoRayCaster caster(sim.world().model(), sim.world().data(), 0);
  std::vector<double> ranges;
  for (auto _ : state) caster.Cast(rays, 100.0, ranges);
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void Culled(benchmark::State& state, const Simulation& sim, const std::vector<Ray>& rays) {
  CulledRayCaster caster(sim.world().model(), sim.world().data(), 0);
  std::vector<double> ranges;
  for (auto _ : state) caster.Cast(rays, 100.0, ranges);
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void Embree(benchmark::State& state, const Simulation& sim, const std::vector<Ray>& rays) {
  auto caster = EmbreeRayCaster::Create(sim.world().model(), sim.world().data(), {}, 0);
  if (!caster) throw std::runtime_error(caster.error());
  std::vector<double> ranges;
  for (auto _ : state) (*caster)->Cast(rays, 100.0, ranges);
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_LidarSweep_Embree(benchmark::State& s) { auto sim = MakeSim({}); Embree(s, *sim, LidarRays(*sim)); }
void BM_DepthFrame_Embree(benchmark::State& s) { auto sim = MakeSim({}); Embree(s, *sim, DepthRays(*sim)); }
void BM_LidarSweep_Culled(benchmark::State& s) { auto sim = MakeSim({}); Culled(s, *sim, LidarRays(*sim)); }
void BM_DepthFrame_Culled(benchmark::State& s) { auto sim = MakeSim({}); Culled(s, *sim, DepthRays(*sim)); }
void BM_LidarSweep_PlainMjRay(benchmark::State& s) { auto sim = MakeSim({}); PlainLoop(s, *sim, LidarRays(*sim)); }
void BM_LidarSweep_Backend(benchmark::State& s) { auto sim = MakeSim({}); Backend(s, *sim, LidarRays(*sim)); }
void BM_DepthFrame_PlainMjRay(benchmark::State& s) { auto sim = MakeSim({}); PlainLoop(s, *sim, DepthRays(*sim)); }
void BM_DepthFrame_Backend(benchmark::State& s) { auto sim = MakeSim({}); Backend(s, *sim, DepthRays(*sim)); }

// The closed-loop benchmark's forest (bench/closed_loop/forest_scenario.hpp) of n trees: one full
// LiDAR sweep (ring by ring, as LidarSim casts a block of columns) and one depth frame from the
// robot's start, with the Embree backend on all cores. The 600 / 10 ratio is issue 14's scale
// figure for the ray casting alone.
std::unique_ptr<Simulation> MakeForest(int trees) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("bipednav_sim_bench_forest_" + std::to_string(trees) + ".yaml")).string();
  std::ofstream(path) << bench::ForestScenarioYaml(trees, 14, 40.0);
  return MakeSim({}, path);
}

void BM_ForestLidarSweep_Embree(benchmark::State& s) {
  auto sim = MakeForest(static_cast<int>(s.range(0)));
  const std::vector<Ray> by_column = LidarRays(*sim);
  std::vector<Ray> by_ring;
  const int rings = 16, columns = static_cast<int>(by_column.size()) / rings;
  for (int r = 0; r < rings; ++r) {
    for (int c = 0; c < columns; ++c) by_ring.push_back(by_column[c * rings + r]);
  }
  Embree(s, *sim, by_ring);
}
// The same sweep column by column (each packet one column's 16 rings), as LidarSim cast before.
void BM_ForestLidarByColumn_Embree(benchmark::State& s) {
  auto sim = MakeForest(static_cast<int>(s.range(0)));
  Embree(s, *sim, LidarRays(*sim));
}
void BM_ForestDepthFrame_Embree(benchmark::State& s) {
  auto sim = MakeForest(static_cast<int>(s.range(0)));
  Embree(s, *sim, DepthRays(*sim));
}

void SimSecond(benchmark::State& state, const SensorSuiteConfig& sensors) {
  auto sim = MakeSim(sensors);
  const int steps = static_cast<int>(std::lround(1.0 / sim->step_size()));
  for (auto _ : state) {
    for (int k = 0; k < steps; ++k) benchmark::DoNotOptimize(sim->Step(Twist2D{0.4, 0.0, 0.1}));
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SimSecond_DefaultSensors(benchmark::State& s) { SimSecond(s, SensorSuiteConfig{}); }
void BM_SimSecond_NativeSensors(benchmark::State& s) {
  SensorSuiteConfig n;
  for (DepthCameraConfig* d : {&n.depth_front, &n.depth_rear}) {
    d->width = 848;
    d->height = 480;
    d->rate_hz = 30.0;
  }
  SimSecond(s, n);
}
void BM_SimSecond_NoSensors(benchmark::State& s) {
  SensorSuiteConfig n;
  n.lidar.enabled = n.depth_front.enabled = n.depth_rear.enabled = false;
  SimSecond(s, n);
}

BENCHMARK(BM_LidarSweep_PlainMjRay)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LidarSweep_Backend)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LidarSweep_Culled)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LidarSweep_Embree)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepthFrame_PlainMjRay)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepthFrame_Culled)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepthFrame_Embree)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepthFrame_Backend)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForestLidarSweep_Embree)->Arg(10)->Arg(600)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForestLidarByColumn_Embree)->Arg(10)->Arg(600)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForestDepthFrame_Embree)->Arg(10)->Arg(600)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimSecond_NoSensors)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimSecond_DefaultSensors)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimSecond_NativeSensors)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace bipednav::sim

BENCHMARK_MAIN();
