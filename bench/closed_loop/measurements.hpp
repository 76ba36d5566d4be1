// One measurement of the closed-loop benchmark, each in its own process (isolated_run.hpp):
//   closed loop   the scenario runs as `bipednav run` runs it (its nav/sensors overrides, the
//                 stand-in walker, the navigator), with the given ray backend and ray threads;
//                 `duration_s` > 0 replaces the scenario's duration (the run then stops at that
//                 sim time unless it ends earlier)
//   sensors only  the simulation alone (world, walker, sensors, safety) stepping a constant
//                 command, no navigator: what the sensor rates cost by themselves
// Timing: per-stage wall-clock milliseconds summed over the run (the runner's timing_ms).
#pragma once

#include <map>
#include <string>

#include "nav/common/result.hpp"
#include "sim/core/simulation.hpp"

namespace bipednav::bench {

struct RunSpec {
  std::string scenario_yaml;  // scenario text
  std::string source;         // its name in messages
  sim::RayBackend backend = sim::RayBackend::kEmbree;
  int threads = 0;            // sensor ray-casting threads (<= 0: all cores)
  double duration_s = 0.0;    // > 0: overrides the scenario's duration
};

struct RunRecord {
  std::string outcome;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double cpu_s = 0.0;                        // CPU time of the process, all threads (s)
  double peak_rss_mb = 0.0;
  std::map<std::string, double> stage_ms;    // summed over the run
  std::map<std::string, long> stage_calls;
  double real_time_factor() const { return wall_time_s > 0.0 ? sim_time_s / wall_time_s : 0.0; }
};

Result<RunRecord> MeasureClosedLoop(const RunSpec& spec);

/// The simulation alone for `sim_time_s` with `sensors` (backend and threads inside), walking
/// `command`; cpu_s is the process CPU time of the stepping loop alone (no setup).
Result<RunRecord> MeasureSensorsOnly(const RunSpec& world, const sim::SensorSuiteConfig& sensors, double sim_time_s,
                                     const Twist2D& command);

}  // namespace bipednav::bench
