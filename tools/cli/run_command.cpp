// `bipednav run SCENARIO.yaml [--metrics FILE.json] [--video FILE.mp4] [--record RUN.mcap] [--foxglove [PORT]]
// [--card F.png] ...`
// (docs/cli.md): builds the world, runs sensors, navigator and walking controller in one
// process and reports. Exit 0 success; 1 collision, timeout, navigation failure, a run that could
// not start (the Digit link refused, ...) or was stopped by SIGINT/SIGTERM; 2 bad input.
// Every input and output is checked before the run starts (the scenario as `check` checks it,
// the options, every output path); from then on every ending writes the metrics file (outcome
// `failed` with the reason when the run could not start or was stopped).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "sim/controller/aligned_controller.hpp"
#include "sim/digit_link/digit_link.hpp"
#include "sim/digit_link/world_alignment.hpp"
#include "sim/metrics/run_metrics.hpp"
#include "tools/cli/command.hpp"
#include "tools/cli/data_dir.hpp"
#include "tools/cli/output_paths.hpp"
#include "tools/cli/parameters.hpp"
#include "tools/cli/run_observers.hpp"
#include "tools/cli/run_recording.hpp"
#include "tools/cli/scenario_setup.hpp"
#include "tools/cli/stop_signals.hpp"

namespace bipednav::cli {
namespace {

struct RunCliOptions {
  std::string scenario;
  std::string metrics;
  std::string video;
  std::string video_size = "1280x720";
  int video_fps = 30;
  bool top_down = false;
  std::string figure;
  std::vector<double> figure_times;
  std::int64_t seed = -1;
  bool realtime = false;
  bool pipelined = false;
  std::string localization;  // empty: the default (loam)
  bool no_progress = false;
  bool verbose = false;
  std::string controller;  // empty: the scenario's robot.controller
  std::string digit_host;
  double digit_watchdog = sim::DigitLinkConfig{}.robot_watchdog_timeout;
  std::string robot_mjcf;  // empty: DATA_DIR/models/digit.xml
  std::string robot_urdf;  // empty: DATA_DIR/models/digit.urdf
  std::string record;
  int record_lidar_every = 5;
  std::string card;
  std::string foxglove;                   // the port text; empty with the flag alone
  CLI::Option* foxglove_flag = nullptr;   // count() > 0: --foxglove was given
  std::string foxglove_bind = "127.0.0.1";
  CLI::Option* foxglove_bind_flag = nullptr;
  std::vector<std::string> set;  // --set KEY=VALUE, in order
  int threads = 0;                // --threads N; 0: all cores
};

/// --record and --foxglove [PORT], or what is wrong with them.
Result<RecordingOptions> ParseRecording(const RunCliOptions& o) {
  RecordingOptions r;
  r.mcap_path = o.record;
  r.lidar_every = o.record_lidar_every;
  r.foxglove_bind = o.foxglove_bind;
  r.card_path = o.card;
  if (o.foxglove_flag == nullptr || o.foxglove_flag->count() == 0) {
    if (o.foxglove_bind_flag != nullptr && o.foxglove_bind_flag->count() > 0) {
      return MakeError("--foxglove-bind needs --foxglove");
    }
    return r;
  }
  if (o.foxglove.empty()) {
    r.foxglove_port = 8765;
    return r;
  }
  try {
    std::size_t used = 0;
    const int port = std::stoi(o.foxglove, &used);
    if (used == o.foxglove.size() && port >= 0 && port <= 65535) {
      r.foxglove_port = static_cast<std::uint16_t>(port);
      return r;
    }
  } catch (...) {
  }
  return MakeError("--foxglove: the port must be an integer in [0, 65535] (0: any free port), got '" + o.foxglove + "'");
}

bool ParseSize(const std::string& s, int& w, int& h) {
  const auto x = s.find('x');
  if (x == std::string::npos) return false;
  try {
    w = std::stoi(s.substr(0, x));
    h = std::stoi(s.substr(x + 1));
  } catch (...) {
    return false;
  }
  return w >= 16 && h >= 16 && w <= 3840 && h <= 2160 && w % 2 == 0 && h % 2 == 0;
}

/// The command line's changes to the scenario's run options; what is wrong otherwise.
Result<bool> ApplyCommandLine(const RunCliOptions& o, sim::RunOptions& options) {
  options.metrics_path = o.metrics;
  options.video_path = o.video;
  if (!ParseSize(o.video_size, options.video_width, options.video_height)) {
    return MakeError("--video-size must be WIDTHxHEIGHT with even numbers in [16, 3840] x [16, 2160], got '" +
                     o.video_size + "'");
  }
  options.video_fps = o.video_fps;
  options.video_top_down = o.top_down;
  options.figure_path = o.figure;
  options.figure_times = o.figure_times;
  if (!o.figure.empty() && o.figure_times.empty()) return MakeError("--figure needs --figure-times t1,t2,...");
  if (o.seed >= 0) options.seed = static_cast<std::uint64_t>(o.seed);
  options.realtime = o.realtime;
  options.pipelined = o.pipelined;
  options.verbose = o.verbose;
  options.progress = !o.no_progress && isatty(STDERR_FILENO);
  if (!o.localization.empty()) {
    auto source = odometry::ParseLocalizationSource(o.localization);
    if (!source) return MakeError("--localization: " + source.error());
    options.nav.localization = *source;
  }
  auto sets = ApplySetOptions(o.set, options);
  if (!sets) return MakeError(sets.error());
  options.simulation.sensors.ray_threads = o.threads;
  for (const auto& [option, path] : {std::pair<const char*, std::string>{"--metrics", o.metrics},
                                     {"--video", o.video}, {"--figure", o.figure}, {"--record", o.record},
                                     {"--card", o.card}}) {
    if (path.empty()) continue;
    auto ok = CheckOutputPath(option, path);
    if (!ok) return MakeError(ok.error());
  }
  return true;
}

/// The metrics of a run that never reached its first step: what is known, null for the rest.
sim::RunMetrics NotStartedMetrics(const ScenarioSetup& setup, const std::string& reason, double wall_s) {
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  sim::RunMetrics m;
  m.scenario = setup.scenario.name;
  m.seed = setup.options.seed.value_or(setup.scenario.seed);
  m.outcome = sim::RunOutcome::kFailed;
  m.outcome_detail = reason;
  m.min_clearance_m = m.final_xy_error_m = m.final_yaw_error_rad = unknown;
  m.wall_time_s = wall_s;
  m.localization.source = odometry::ToString(setup.options.nav.localization);
  m.localization.ate_rmse_m = m.localization.final_drift_pct = unknown;
  return m;
}

/// Writes the metrics (or the summary line without --metrics) and reports a failure; the exit status.
int Report(const sim::RunMetrics& metrics, const sim::RunOptions& options, const CommandIo& io) {
  if (!options.metrics_path.empty()) {
    auto written = sim::WriteMetricsFile(metrics, options.metrics_path);
    if (!written) {
      io.err << "bipednav run: " << written.error() << "\n";
      io.out << sim::SummaryLine(metrics) << "\n";  // the outcome is not lost
      return kExitBadInput;
    }
  } else {
    io.out << sim::SummaryLine(metrics) << "\n";
  }
  if (!metrics.success()) io.err << "bipednav run: " << sim::ToString(metrics.outcome) << ": " << metrics.outcome_detail << "\n";
  return metrics.success() ? kExitSuccess : kExitRunFailed;
}

int RunRun(const RunCliOptions& o, const CommandIo& io) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  StopOnSignals signals;
  auto models = ResolveModelPaths(o.robot_mjcf, o.robot_urdf);
  if (!models) {
    io.err << "bipednav run: " << models.error() << "\n";
    return kExitBadInput;
  }
  auto setup = LoadScenarioSetup(o.scenario, *models);
  if (!setup) {
    io.err << setup.error() << "\n";
    return kExitBadInput;
  }
  sim::RunOptions& options = setup->options;
  auto applied = ApplyCommandLine(o, options);
  if (!applied) {
    io.err << "bipednav run: " << applied.error() << "\n";
    return kExitBadInput;
  }
  auto recording_options = ParseRecording(o);
  if (!recording_options) {
    io.err << "bipednav run: " << recording_options.error() << "\n";
    return kExitBadInput;
  }
  options.stop = signals.stop_flag();
  const std::string controller = o.controller.empty() ? sim::ToString(setup->scenario.robot.controller) : o.controller;
  if (controller != "standin" && controller != "digit") {
    io.err << "bipednav run: --controller must be standin or digit, got '" << controller << "'\n";
    return kExitBadInput;
  }
  std::optional<sim::DigitLinkConfig> link_config;
  if (controller == "digit") {
    if (o.digit_host.empty()) {
      io.err << (o.controller.empty() ? setup->scenario.source + ": robot.controller: 'digit'" : std::string("--controller digit"))
             << " needs --digit-host HOST[:PORT]\n";
      return kExitBadInput;
    }
    sim::DigitLinkConfig base;
    base.robot_watchdog_timeout = o.digit_watchdog;
    auto config = sim::DigitLinkConfigForHost(o.digit_host, base);
    if (!config) {
      io.err << "bipednav run: --digit-host: " << config.error() << "\n";
      return kExitBadInput;
    }
    link_config = *config;
    // The robot is contacted only once everything else is known to be valid.
    auto valid = ValidateRun(*setup);
    if (!valid) {
      io.err << valid.error() << "\n";
      return kExitBadInput;
    }
  }
  auto recording = RunRecording::Create(*recording_options, setup->scenario, io);
  if (!recording) {
    io.err << "bipednav run: " << recording.error() << "\n";
    return kExitBadInput;
  }
  RunRecording* rec = recording->get();
  // From here on every ending writes the metrics.
  const auto not_started = [&](const std::string& why) {
    const sim::RunMetrics m = NotStartedMetrics(*setup, "the run could not start: " + why, wall());
    if (rec != nullptr) rec->Finish(m, 0.0);
    return Report(m, options, io);
  };
  std::unique_ptr<sim::WalkingController> walking;
  if (link_config) {
    auto link = sim::DigitLink::Create(*link_config, signals.stop_flag());
    if (!link) {
      const std::string why = signals.SignalName().empty() ? "" : " (stopped by " + signals.SignalName() + ")";
      return not_started("Digit link: " + link.error() + why);
    }
    // The simulated world follows the robot: its reported start is the scenario's start.
    const Eigen::Isometry3d align = sim::ScenarioFromRobotWorld((*link)->State().base_in_world, setup->scenario.robot.start);
    walking = std::make_unique<sim::AlignedController>(std::move(*link), align);
  } else {
    auto walker = MakeStandIn(*setup);
    if (!walker) {
      io.err << walker.error() << "\n";
      return kExitBadInput;
    }
    walking = std::move(*walker);
  }
  auto runner = BuildRunner(*setup, std::move(walking));
  if (!runner) {
    io.err << runner.error() << "\n";
    return kExitBadInput;
  }
  auto observers = RunObservers::Create(options, (*runner)->simulation(), setup->scenario, io);
  if (!observers) return not_started(observers.error());
  sim::RunMetrics metrics = (*runner)->Run([&](const sim::StepView& v) {
    (*observers)->OnStep(v);
    if (rec != nullptr) rec->OnStep(v);
  });
  if (!signals.SignalName().empty() && metrics.outcome == sim::RunOutcome::kFailed) {
    metrics.outcome_detail = "stopped by " + signals.SignalName() + " (" + metrics.outcome_detail + ")";
  }
  (*observers)->Finish((*runner)->simulation(), metrics);
  if (rec != nullptr) rec->Finish(metrics, (*runner)->simulation().time());
  return Report(metrics, options, io);
}

}  // namespace

Command AddRunCommand(CLI::App& parent, const CommandIo& io) {
  auto o = std::make_shared<RunCliOptions>();
  CLI::App* app = parent.add_subcommand("run", "Run a scenario closed-loop: simulated Digit, sensors and the whole navigation stack");
  app->add_option("SCENARIO.yaml", o->scenario, "Scenario file (docs/scenario-format.md)")->required()->type_name("");
  app->add_option("--metrics", o->metrics, "Write the run's metrics as JSON to this file (docs/metrics.md); "
                                           "without it a one-line summary goes to stdout")->type_name("FILE.json");
  app->add_option("--video", o->video, "Render the run headlessly into this H.264 MP4 file")->type_name("FILE.mp4");
  app->add_option("--video-size", o->video_size, "Video frame size (default 1280x720)")->type_name("WxH");
  app->add_option("--video-fps", o->video_fps, "Video frames per second of sim time (default 30)")
      ->check(CLI::Range(1, 120))->type_name("N");
  app->add_option("--figure", o->figure, "Write top-down snapshots at --figure-times side by side into this PNG "
                                         "(the paper's figure strips)")->type_name("FILE.png");
  app->add_option("--figure-times", o->figure_times, "Sim times of the figure's panels, comma separated")
      ->delimiter(',')->check(CLI::NonNegativeNumber)->type_name("t1,t2,...");
  app->add_flag("--top-down", o->top_down, "Fixed top-down video camera instead of the chase camera");
  app->add_option("--seed", o->seed, "Override the scenario's seed (same seed, same result)")
      ->check(CLI::NonNegativeNumber)->type_name("N");
  app->add_flag("--realtime", o->realtime, "Pace sim time to the wall clock");
  app->add_option("--localization", o->localization, "Localisation source: loam (default, as in the paper) or ground_truth")
      ->type_name("SOURCE");
  app->add_option("--controller", o->controller, "Walking controller: standin (simulated) or digit (the real robot or "
                                                 "Agility's simulator over the JSON API); default: the scenario's robot.controller")
      ->type_name("KIND");
  app->add_option("--digit-host", o->digit_host, "Digit's JSON API endpoint (port 8080 by default); the run is paced to "
                                                 "the wall clock and the simulated sensors see the scenario around the robot")
      ->type_name("HOST[:PORT]");
  app->add_option("--digit-watchdog", o->digit_watchdog, "Robot-side watchdog of the Digit link: when no kinematics reply "
                                                         "arrives for this long (s), the robot is sent zero velocity at once "
                                                         "and the run ends (default 0.2; at least 0.1)")
      ->check(CLI::PositiveNumber)->type_name("SECONDS");
  app->add_option("--robot-mjcf", o->robot_mjcf, "Robot model for the simulator (default: DATA_DIR/models/digit.xml; "
                                                "see `bipednav info`)")
      ->check(CLI::ExistingFile)->type_name("FILE");
  app->add_option("--robot-urdf", o->robot_urdf, "Robot description for the navigation stack (default: "
                                                "DATA_DIR/models/digit.urdf)")
      ->check(CLI::ExistingFile)->type_name("FILE");
  app->add_option("--record", o->record, "Record the run into this MCAP file for Foxglove: clouds, both costmaps, paths, "
                                       "TEB trajectory, tracked movers, estimate and truth, executive log, velocities "
                                       "(README 'Recording and live view')")->type_name("RUN.mcap");
  app->add_option("--card", o->card, "Draw a run card into this PNG: the route over the final global map and time plots "
                                   "of commanded and measured speed, clearance, localisation error, executive state and "
                                   "per-stage compute time (needs python3-matplotlib)")->type_name("FILE.png");
  app->add_option("--record-lidar-every", o->record_lidar_every, "Record (and serve) every N-th LiDAR sweep "
                                                                 "(default 5: 2 Hz of the 10 Hz LiDAR; 0: none)")
      ->check(CLI::Range(0, 1000))->type_name("N");
  o->foxglove_flag = app->add_option("--foxglove", o->foxglove, "Serve the same channels live over the Foxglove WebSocket "
                                                                "protocol on PORT (default 8765; 0: any free port); "
                                                                "combine with --realtime to watch the run as it happens")
      ->expected(0, 1)->type_name("[PORT]");
  o->foxglove_bind_flag = app->add_option("--foxglove-bind", o->foxglove_bind, "Address the live server listens on (default 127.0.0.1; "
                                                       "0.0.0.0 for every interface)")->type_name("ADDR");
  app->add_option("--set", o->set, "Override one parameter after the scenario's nav:/sensors: sections, e.g. "
                                 "--set nav.max_vel_x=0.4 (repeatable; `bipednav config` lists every key)")
      ->type_name("KEY=VALUE")->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app->add_option("--threads", o->threads, "Threads of the sensor ray casting, LOAM and TEB; above 1, LOAM's match "
                                         "also runs beside the next sweep's simulation (default 0: every core; any "
                                         "count gives the same run; the sweep gives each of its runs a share of the "
                                         "cores)")
      ->check(CLI::Range(0, 256))->type_name("N");
  app->add_flag("--pipelined", o->pipelined, "Navigate on sim step k while sim step k+1 runs, side by side on the "
                                             "--threads threads; the command takes effect one sim step later "
                                             "(not the same run as without; any thread count gives the same run)");
  app->add_flag("-v,--verbose", o->verbose, "Print the navigator's state transitions (with sim time and reason) on stderr");
  app->add_flag("--no-progress", o->no_progress, "No live progress line on stderr (it is shown only on a terminal)");
  app->footer(DescribeDataDirLookup() + "\nExit status: 0 success; 1 collision, timeout, navigation failure, a run that could not start (e.g. the "
              "Digit link refused) or was stopped by SIGINT/SIGTERM (metrics still written, outcome failed with the "
              "reason); 2 bad input or usage (checked before the run starts, output paths included).");
  return Command{app, [o, io]() { return RunRun(*o, io); }};
}

}  // namespace bipednav::cli
