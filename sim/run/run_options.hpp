// What `bipednav run` was asked to do, beyond the scenario file: outputs, overrides, pacing.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "nav/navigator/navigator_config.hpp"
#include "sim/core/simulation.hpp"
#include "sim/walker/standin_walker.hpp"

namespace bipednav::sim {

struct RunOptions {
  std::string metrics_path;            // empty: one summary line on stdout
  std::string video_path;              // empty: no video
  int video_width = 1280, video_height = 720, video_fps = 30;
  bool video_top_down = false;         // fixed top-down camera instead of the chase camera
  std::string figure_path;             // empty: no figure strip
  std::vector<double> figure_times;    // sim times of the figure's panels (s)
  std::optional<std::uint64_t> seed;   // overrides the scenario's seed
  bool realtime = false;               // pace sim time to the wall clock
  // Pipelined (opt-in, docs/benchmarks.md): the navigator's step on the sensor output of sim step
  // k runs side by side with sim step k + 1 (on simulation.sensors.ray_threads threads), so its
  // command reaches the walker one sim step later than in the default order. Any thread count
  // gives the same run; not the same run as the default order. The StepObserver then sees the
  // simulation one step ahead of the sensor output the navigator used.
  bool pipelined = false;
  bool progress = false;               // live progress line on stderr
  bool verbose = false;                // navigator state transitions on stderr
  nav::NavigatorConfig nav;            // effective navigation parameters (defaults + overrides)
  SimulationConfig simulation;         // effective sensor and loop parameters
  StandInWalkerConfig walker;          // stand-in walker limits
  /// Checked once per step: when it points at true, the run ends as failed ("stopped on
  /// request") and the controller is stopped (set from SIGINT/SIGTERM by the program).
  const std::atomic<bool>* stop = nullptr;
};

}  // namespace bipednav::sim
