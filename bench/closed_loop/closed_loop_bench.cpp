// Closed-loop benchmark (issue #14): the whole loop (sensors, navigator, walker) side by side for
// every ray backend and sensor thread count, in one run, each configuration in a fresh process.
//   1. one scenario for a fixed sim time: per-stage wall-clock ms per simulated second, the
//      real-time factor, CPU seconds per sim second and peak memory
//   2. the forest-scale series (forest_scenario.hpp; 10/50/200/600 trees, ground-truth
//      localisation): sensor simulation ms per 5 ms step and the real-time factor per backend,
//      closed loop (wall clock) and for the sensors alone (CPU time: robust to other load)
//   3. native sensor rates (2 x D430 848x480 at 30 Hz + VLP-16), simulation alone: real-time factor
//   4. with --all-scenarios: every scenarios/*.yaml to its end, real-time factor and sim seconds
//      per CPU second per backend
// Repetitions (--repeat) are interleaved across configurations and reported as medians, so load
// from other processes spreads over all columns alike. Run from the repository root:
//   ./build/bench/closed_loop/closed_loop_bench [--sim-time 30] [--repeat 3] [--all-scenarios]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "bench/closed_loop/forest_scenario.hpp"
#include "bench/closed_loop/measurements.hpp"
#include "bench/closed_loop/report_table.hpp"

namespace bipednav::bench {
namespace {

struct Options {
  std::string scenario = "scenarios/paper_sim_static.yaml";
  double sim_time = 30.0;
  std::vector<std::string> backends = {"embree", "culled", "mujoco"};
  std::vector<int> threads = {1, 2};
  int repeat = 1;
  std::vector<int> forest = {10, 50, 200, 600};
  double forest_sim_time = 40.0;
  int forest_threads = 2;
  double native_sim_time = 2.0;
  bool all_scenarios = false;
};

struct Column {
  sim::RayBackend backend;
  int threads;
  std::string Label() const { return std::string(sim::ToString(backend)) + " " + std::to_string(threads) + "t"; }
};

// /proc/loadavg's 1, 5 and 15 minute figures: other work on the machine inflates wall times.
std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c + " (" + std::to_string(std::thread::hardware_concurrency()) + " cores)";
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `measure` for every column `repeat` times, interleaved; medians per column.
std::vector<RunRecord> Measure(const std::string& what, const std::vector<Column>& columns, int repeat,
                               const std::function<Result<RunRecord>(const Column&)>& measure) {
  std::vector<std::vector<RunRecord>> runs(columns.size());
  for (int r = 0; r < repeat; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::cerr << "  " << what << ": " << columns[c].Label() << " (" << r + 1 << "/" << repeat << ")\n";
      auto rec = measure(columns[c]);
      if (!rec) throw std::runtime_error(rec.error());
      runs[c].push_back(*rec);
    }
  }
  std::vector<RunRecord> out;
  for (auto& rs : runs) out.push_back(Median(rs));
  return out;
}

void ClosedLoopTable(const Options& o, const std::vector<Column>& columns) {
  const std::string yaml = ReadFile(o.scenario);
  const auto recs = Measure("closed loop", columns, o.repeat, [&](const Column& c) {
    return MeasureClosedLoop(RunSpec{yaml, o.scenario, c.backend, c.threads, o.sim_time});
  });
  std::vector<std::string> labels;
  for (const Column& c : columns) labels.push_back(c.Label());
  std::cout << "\n### Closed loop: " << o.scenario << ", " << o.sim_time << " s of sim time (ms per simulated second)\n\n";
  std::cout << StageTable(labels, recs);
}

void ForestTable(const Options& o, const std::vector<sim::RayBackend>& backends) {
  std::vector<Column> columns;
  for (sim::RayBackend b : backends) columns.push_back(Column{b, o.forest_threads});
  std::vector<std::string> labels;
  for (const Column& c : columns) labels.push_back(c.Label());
  std::vector<std::vector<RunRecord>> rows, alone;
  for (int n : o.forest) {
    const std::string yaml = ForestScenarioYaml(n, 14, o.forest_sim_time);
    const std::string name = "forest_" + std::to_string(n);
    rows.push_back(Measure("forest " + std::to_string(n), columns, o.repeat, [&](const Column& c) {
      return MeasureClosedLoop(RunSpec{yaml, name, c.backend, c.threads, 0.0});
    }));
    // The same walk without the navigator: straight down the corridor at 0.5 m/s.
    alone.push_back(Measure("forest " + std::to_string(n) + ", sensors alone", columns, o.repeat, [&](const Column& c) {
      sim::SensorSuiteConfig s;
      s.ray_backend = c.backend;
      s.ray_threads = c.threads;
      return MeasureSensorsOnly(RunSpec{yaml, name, c.backend, c.threads, 0.0}, s, o.forest_sim_time, Twist2D{0.5, 0.0, 0.0});
    }));
  }
  std::cout << "\n### Forest scale: the same 12 m walk through n trees, " << o.forest_sim_time
            << " s at most, ground-truth localisation\n\n";
  std::cout << ForestTable(o.forest, labels, rows, alone);
}

void NativeTable(const Options& o, const std::vector<Column>& columns) {
  sim::SensorSuiteConfig native;
  for (sim::DepthCameraConfig* d : {&native.depth_front, &native.depth_rear}) {
    d->width = 848;
    d->height = 480;
    d->rate_hz = 30.0;
  }
  const std::string yaml = ReadFile(o.scenario);
  std::vector<std::string> labels;
  std::vector<RunRecord> defaults, natives;
  for (const Column& c : columns) labels.push_back(c.Label());
  for (const auto& [sensors, out] : {std::pair{sim::SensorSuiteConfig{}, &defaults}, std::pair{native, &natives}}) {
    *out = Measure(out == &natives ? "native sensors" : "default sensors", columns, o.repeat, [&](const Column& c) {
      sim::SensorSuiteConfig s = sensors;
      s.ray_backend = c.backend;
      s.ray_threads = c.threads;
      return MeasureSensorsOnly(RunSpec{yaml, o.scenario, c.backend, c.threads, 0.0}, s, o.native_sim_time,
                                Twist2D{0.4, 0.0, 0.1});
    });
  }
  std::cout << "\n### Sensor simulation alone (world, walker, sensors, safety; no navigator), " << o.native_sim_time
            << " s in " << o.scenario << "\n\n";
  std::cout << SensorRateTable(labels, defaults, natives);
}

void ScenariosTable(const Options& o, const std::vector<Column>& columns) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator("scenarios")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<std::string> labels;
  for (const Column& c : columns) labels.push_back(c.Label());
  std::vector<std::vector<RunRecord>> rows;
  for (const std::string& f : files) {
    const std::string yaml = ReadFile(f);
    rows.push_back(Measure(f, columns, o.repeat, [&](const Column& c) {
      return MeasureClosedLoop(RunSpec{yaml, f, c.backend, c.threads, 0.0});
    }));
  }
  std::cout << "\n### Every scenario to its end: real-time factor (outcome)\n\n";
  std::cout << ScenarioTable(files, labels, rows);
}

int Main(int argc, char** argv) {
  CLI::App app{"Closed-loop benchmark: stages, real-time factor and memory per ray backend and thread count"};
  Options o;
  app.add_option("--scenario", o.scenario, "Scenario of tables 1 and 3 (default scenarios/paper_sim_static.yaml)");
  app.add_option("--sim-time", o.sim_time, "Sim seconds of the closed-loop table (default 30)");
  app.add_option("--backends", o.backends, "Ray backends, comma separated (default embree,culled,mujoco)")->delimiter(',');
  app.add_option("--threads", o.threads, "Sensor thread counts, comma separated (default 1,2)")->delimiter(',');
  app.add_option("--repeat", o.repeat, "Runs per configuration, interleaved; medians reported (default 1)");
  app.add_option("--forest", o.forest, "Tree counts of the forest series, comma separated; 0 skips it (default 10,50,200,600)")
      ->delimiter(',');
  app.add_option("--forest-sim-time", o.forest_sim_time, "Sim seconds at most per forest run (default 40)");
  app.add_option("--forest-threads", o.forest_threads, "Sensor threads of the forest series (default 2)");
  app.add_option("--native-sim-time", o.native_sim_time, "Sim seconds of the sensor-rate table; 0 skips it (default 2)");
  app.add_flag("--all-scenarios", o.all_scenarios, "Also run every scenarios/*.yaml to its end per backend");
  CLI11_PARSE(app, argc, argv);
  if (o.repeat < 1 || o.sim_time <= 0.0) {
    std::cerr << "closed_loop_bench: --repeat must be >= 1 and --sim-time > 0\n";
    return 2;
  }
  std::vector<sim::RayBackend> backends;
  std::vector<Column> columns;
  for (const std::string& name : o.backends) {
    auto b = sim::ParseRayBackend(name);
    if (!b) {
      std::cerr << "closed_loop_bench: --backends: " << b.error() << "\n";
      return 2;
    }
    backends.push_back(*b);
    for (int t : o.threads) columns.push_back(Column{*b, t});
  }
  std::cout << "Load average before: " << LoadAverage() << "\n";
  try {
    ClosedLoopTable(o, columns);
    if (!o.forest.empty() && o.forest.front() > 0) ForestTable(o, backends);
    if (o.native_sim_time > 0.0) NativeTable(o, columns);
    if (o.all_scenarios) ScenariosTable(o, columns);
    std::cout << "\nLoad average after: " << LoadAverage() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "closed_loop_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace bipednav::bench

int main(int argc, char** argv) { return bipednav::bench::Main(argc, argv); }
