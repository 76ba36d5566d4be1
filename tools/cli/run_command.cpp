// `bipednav run SCENARIO.yaml [--metrics FILE.json] [--video FILE.mp4] [--record RUN.mcap] [--foxglove [PORT]]
// [--card F.png] ...`
// (DESIGN.md §3.2): builds the world, runs sensors, navigator and walking controller in one
// process and reports. Exit 0 success; 1 collision, timeout or navigation failure; 2 bad input.
// The metrics file is written on every path that got as far as running (also on failures).
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>

#include "sim/controller/aligned_controller.hpp"
#include "sim/digit_link/digit_link.hpp"
#include "sim/digit_link/world_alignment.hpp"
#include "sim/metrics/run_metrics.hpp"
#include "sim/robot/urdf_robot_description.hpp"
#include "sim/run/scenario_runner.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tools/cli/command.hpp"
#include "tools/cli/data_dir.hpp"
#include "tools/cli/parameters.hpp"
#include "tools/cli/run_observers.hpp"
#include "tools/cli/run_recording.hpp"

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
  std::string localization;  // empty: the default (loam)
  bool no_progress = false;
  bool verbose = false;
  std::string controller;  // empty: the scenario's robot.controller
  std::string digit_host;
  std::string robot_mjcf;  // empty: DATA_DIR/models/digit.xml
  std::string robot_urdf;  // empty: DATA_DIR/models/digit.urdf
  std::string record;
  int record_lidar_every = 5;
  std::string card;
  std::string foxglove;                   // the port text; empty with the flag alone
  CLI::Option* foxglove_flag = nullptr;   // count() > 0: --foxglove was given
  std::string foxglove_bind = "127.0.0.1";
  CLI::Option* foxglove_bind_flag = nullptr;
};

// --record and --foxglove [PORT]; false (with a message) on bad input.
bool ParseRecording(const RunCliOptions& o, RecordingOptions& r, const CommandIo& io) {
  r.mcap_path = o.record;
  r.lidar_every = o.record_lidar_every;
  r.foxglove_bind = o.foxglove_bind;
  r.card_path = o.card;
  if (o.foxglove_flag == nullptr || o.foxglove_flag->count() == 0) {
    if (o.foxglove_bind_flag != nullptr && o.foxglove_bind_flag->count() > 0) {
      io.err << "bipednav run: --foxglove-bind needs --foxglove\n";
      return false;
    }
    return true;
  }
  if (o.foxglove.empty()) {
    r.foxglove_port = 8765;
    return true;
  }
  try {
    std::size_t used = 0;
    const int port = std::stoi(o.foxglove, &used);
    if (used == o.foxglove.size() && port >= 0 && port <= 65535) {
      r.foxglove_port = static_cast<std::uint16_t>(port);
      return true;
    }
  } catch (...) {
  }
  io.err << "bipednav run: --foxglove: the port must be an integer in [0, 65535] (0: any free port), got '" << o.foxglove
         << "'\n";
  return false;
}

struct RobotFiles {
  std::string mjcf;  // simulator model
  std::string urdf;  // navigation side's robot description
};

/// The robot files given on the command line, the others from the data folder (data_dir.hpp).
Result<RobotFiles> ResolveRobotFiles(const RunCliOptions& o) {
  RobotFiles files{o.robot_mjcf, o.robot_urdf};
  if (!files.mjcf.empty() && !files.urdf.empty()) return files;
  auto data = FindDataDir(ThisProcessDataDirInputs());
  if (!data) return MakeError(data.error());
  if (files.mjcf.empty()) files.mjcf = (data->Models() / "digit.xml").string();
  if (files.urdf.empty()) files.urdf = (data->Models() / "digit.urdf").string();
  return files;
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

int RunRun(const RunCliOptions& o, const CommandIo& io) {
  auto scenario = sim::LoadScenario(o.scenario);
  if (!scenario) {
    io.err << scenario.error() << "\n";
    return kExitBadInput;
  }
  sim::RunOptions options;
  options.metrics_path = o.metrics;
  options.video_path = o.video;
  if (!ParseSize(o.video_size, options.video_width, options.video_height)) {
    io.err << "bipednav run: --video-size must be WIDTHxHEIGHT with even numbers in [16, 3840] x [16, 2160], got '"
           << o.video_size << "'\n";
    return kExitBadInput;
  }
  options.video_fps = o.video_fps;
  options.video_top_down = o.top_down;
  options.figure_path = o.figure;
  options.figure_times = o.figure_times;
  if (!o.figure.empty() && o.figure_times.empty()) {
    io.err << "bipednav run: --figure needs --figure-times t1,t2,...\n";
    return kExitBadInput;
  }
  RecordingOptions recording_options;
  if (!ParseRecording(o, recording_options, io)) return kExitBadInput;
  if (o.seed >= 0) options.seed = static_cast<std::uint64_t>(o.seed);
  options.realtime = o.realtime;
  options.verbose = o.verbose;
  options.progress = !o.no_progress && isatty(STDERR_FILENO);
  if (!o.localization.empty()) {
    auto source = odometry::ParseLocalizationSource(o.localization);
    if (!source) {
      io.err << "bipednav run: --localization: " << source.error() << "\n";
      return kExitBadInput;
    }
    options.nav.localization = *source;
  }
  auto overrides = ApplyParameterOverrides(scenario->nav, scenario->sensors, scenario->source, options);
  if (!overrides) {
    io.err << overrides.error() << "\n";
    return kExitBadInput;
  }
  std::string controller = o.controller.empty() ? sim::ToString(scenario->robot.controller) : o.controller;
  if (controller != "standin" && controller != "digit") {
    io.err << "bipednav run: --controller must be standin or digit, got '" << controller << "'\n";
    return kExitBadInput;
  }
  if (controller == "digit" && o.digit_host.empty()) {
    io.err << (o.controller.empty() ? scenario->source + ": robot.controller: 'digit'" : std::string("--controller digit"))
           << " needs --digit-host HOST[:PORT]\n";
    return kExitBadInput;
  }
  auto robot_files = ResolveRobotFiles(o);
  if (!robot_files) {
    io.err << "bipednav run: " << robot_files.error() << "\n";
    return kExitBadInput;
  }
  // The navigation side's robot description comes from the URDF (footprint, base height).
  auto robot = sim::LoadRobotDescription(robot_files->urdf);
  if (!robot) {
    io.err << "bipednav run: " << robot.error() << "\n";
    return kExitBadInput;
  }
  options.nav.footprint_radius = robot->footprint_radius;
  options.simulation.robot_mjcf = robot_files->mjcf;
  std::unique_ptr<sim::WalkingController> walking;
  if (controller == "digit") {
    auto link_config = sim::DigitLinkConfigForHost(o.digit_host);
    if (!link_config) {
      io.err << "bipednav run: --digit-host: " << link_config.error() << "\n";
      return kExitBadInput;
    }
    auto link = sim::DigitLink::Create(*link_config);
    if (!link) {
      io.err << "bipednav run: Digit link: " << link.error() << "\n";
      return kExitRunFailed;
    }
    // The simulated world follows the robot: its reported start is the scenario's start.
    const Eigen::Isometry3d align = sim::ScenarioFromRobotWorld((*link)->State().base_in_world, scenario->robot.start);
    walking = std::make_unique<sim::AlignedController>(std::move(*link), align);
  } else {
    auto walker = sim::StandInWalker::Create(options.walker, scenario->robot.start, 0.0);
    if (!walker) {
      io.err << "bipednav run: " << walker.error() << "\n";
      return kExitBadInput;
    }
    walking = std::make_unique<sim::StandInWalker>(std::move(*walker));
  }
  auto runner = sim::ScenarioRunner::Create(*scenario, options, std::move(walking));
  if (!runner) {
    io.err << o.scenario << ": " << runner.error() << "\n";
    return kExitBadInput;
  }
  auto observers = RunObservers::Create(options, (*runner)->simulation(), *scenario, io);
  if (!observers) {
    io.err << "bipednav run: " << observers.error() << "\n";
    return kExitBadInput;
  }
  auto recording = RunRecording::Create(recording_options, *scenario, io);
  if (!recording) {
    io.err << "bipednav run: " << recording.error() << "\n";
    return kExitBadInput;
  }
  RunRecording* rec = recording->get();
  const sim::RunMetrics metrics = (*runner)->Run([&](const sim::StepView& v) {
    (*observers)->OnStep(v);
    if (rec != nullptr) rec->OnStep(v);
  });
  (*observers)->Finish((*runner)->simulation(), metrics);
  if (rec != nullptr) rec->Finish(metrics, (*runner)->simulation().time());
  if (!options.metrics_path.empty()) {
    auto written = sim::WriteMetricsFile(metrics, options.metrics_path);
    if (!written) {
      io.err << "bipednav run: " << written.error() << "\n";
      return kExitBadInput;
    }
  } else {
    io.out << sim::SummaryLine(metrics) << "\n";
  }
  if (!metrics.success()) io.err << "bipednav run: " << sim::ToString(metrics.outcome) << ": " << metrics.outcome_detail << "\n";
  return metrics.success() ? kExitSuccess : kExitRunFailed;
}

}  // namespace

Command AddRunCommand(CLI::App& parent, const CommandIo& io) {
  auto o = std::make_shared<RunCliOptions>();
  CLI::App* app = parent.add_subcommand("run", "Run a scenario closed-loop: simulated Digit, sensors and the whole navigation stack");
  app->add_option("SCENARIO.yaml", o->scenario, "Scenario file (DESIGN.md section 3.1)")->required()->type_name("");
  app->add_option("--metrics", o->metrics, "Write the run's metrics as JSON to this file (DESIGN.md section 3.3); "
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
  app->add_flag("-v,--verbose", o->verbose, "Print the navigator's state transitions (with sim time and reason) on stderr");
  app->add_flag("--no-progress", o->no_progress, "No live progress line on stderr (it is shown only on a terminal)");
  app->footer(DescribeDataDirLookup() + "\nExit status: 0 success; 1 collision, timeout or navigation failure (metrics still written); 2 bad input or usage.");
  return Command{app, [o, io]() { return RunRun(*o, io); }};
}

}  // namespace bipednav::cli
