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
