#include "bench/closed_loop/measurements.hpp"

#include <chrono>
#include <ctime>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/closed_loop/isolated_run.hpp"
#include "sim/metrics/run_metrics.hpp"
#include "sim/robot/urdf_robot_description.hpp"
#include "sim/run/scenario_runner.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/walker/standin_walker.hpp"
#include "tools/cli/parameters.hpp"

namespace bipednav::bench {
namespace {

template <typename T>
T OrThrow(Result<T> r) {
  if (!r) throw std::runtime_error(r.error());
  return std::move(*r);
}

sim::Scenario LoadSpec(const RunSpec& spec) {
  sim::Scenario s = OrThrow(sim::ParseScenario(spec.scenario_yaml, spec.source));
  if (spec.duration_s > 0.0) s.duration = spec.duration_s;
  return s;
}

std::unique_ptr<sim::StandInWalker> Walker(const sim::StandInWalkerConfig& c, const sim::Scenario& s) {
  return std::make_unique<sim::StandInWalker>(OrThrow(sim::StandInWalker::Create(c, s.robot.start, 0.0)));
}

// The child's work: the run as `bipednav run` sets it up; the metrics JSON out.
std::string ClosedLoop(const RunSpec& spec) {
  const sim::Scenario s = LoadSpec(spec);
  sim::RunOptions options;
  OrThrow(cli::ApplyParameterOverrides(s.nav, s.sensors, s.source, options));
  options.simulation.sensors.ray_backend = spec.backend;
  options.simulation.sensors.ray_threads = spec.threads;
  const RobotDescription robot = OrThrow(sim::LoadRobotDescription("models/digit.urdf"));
  options.nav = options.nav.WithFootprintRadius(robot.footprint_radius);
  auto runner = OrThrow(sim::ScenarioRunner::Create(s, options, Walker(options.walker, s)));
  return sim::ToJson(runner->Run());
}

double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string SensorsOnly(const RunSpec& spec, const sim::SensorSuiteConfig& sensors, double sim_time_s,
                        const Twist2D& command) {
  const sim::Scenario s = LoadSpec(spec);
  sim::SimulationConfig config;
  config.sensors = sensors;
  auto simulation = OrThrow(sim::Simulation::Create(s, config, Walker(sim::StandInWalkerConfig{}, s)));
  const long steps = std::lround(sim_time_s / simulation->step_size());
  const auto start = std::chrono::steady_clock::now();
  const double cpu0 = ProcessCpuSeconds();
  for (long k = 0; k < steps; ++k) simulation->Step(command);
  const double cpu = ProcessCpuSeconds() - cpu0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json j;
  j["outcome"] = "sensors_only";
  j["sim_time_s"] = simulation->time();
  j["wall_time_s"] = wall;
  j["cpu_s"] = cpu;
  j["timing_ms"]["sensor_simulation"] = {{"mean", 1e3 * wall / static_cast<double>(steps)}, {"count", steps}};
  return j.dump();
}

Result<RunRecord> Parse(const IsolatedResult& r) {
  RunRecord rec;
  try {
    const nlohmann::json j = nlohmann::json::parse(r.output);
    rec.outcome = j.at("outcome").get<std::string>();
    rec.sim_time_s = j.at("sim_time_s").get<double>();
    rec.wall_time_s = j.at("wall_time_s").get<double>();
    rec.cpu_s = j.value("cpu_s", 0.0);
    for (const auto& [stage, t] : j.at("timing_ms").items()) {
      const long calls = t.at("count").get<long>();
      rec.stage_ms[stage] = t.at("mean").get<double>() * static_cast<double>(calls);
      rec.stage_calls[stage] = calls;
    }
  } catch (const std::exception& e) {
    return MakeError(std::string("unreadable measurement: ") + e.what());
  }
  if (rec.cpu_s == 0.0) rec.cpu_s = r.cpu_s;  // the whole process, when the run did not time itself
  rec.peak_rss_mb = r.peak_rss_mb;
  return rec;
}

}  // namespace

Result<RunRecord> MeasureClosedLoop(const RunSpec& spec) {
  auto r = RunIsolated([&] { return ClosedLoop(spec); });
  if (!r) return MakeError(spec.source + ": " + r.error());
  return Parse(*r);
}

Result<RunRecord> MeasureSensorsOnly(const RunSpec& spec, const sim::SensorSuiteConfig& sensors, double sim_time_s,
                                     const Twist2D& command) {
  auto r = RunIsolated([&] { return SensorsOnly(spec, sensors, sim_time_s, command); });
  if (!r) return MakeError(spec.source + ": " + r.error());
  return Parse(*r);
}

}  // namespace bipednav::bench
