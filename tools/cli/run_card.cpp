#include "tools/cli/run_card.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/run_record/run_channels.hpp"
#include "tools/cli/data_dir.hpp"

extern char** environ;

namespace bipednav::cli {
namespace {

namespace fs = std::filesystem;
using sim::RunChannel;

// Runs argv[0] with its arguments (no shell), stdout silenced, stderr inherited; the exit code,
// or -1 if it could not start.
int RunProgram(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Temp(const std::string& path, const std::string& what) {
  return path + "." + what + std::to_string(getpid());
}

nlohmann::json ScenarioJson(const sim::Scenario& s) {
  using nlohmann::json;
  json j{{"name", s.name},
         {"start", {s.robot.start.x, s.robot.start.y, s.robot.start.yaw}},
         {"xy_tolerance", s.success.xy_tolerance},
         {"goals", json::array()},
         {"obstacles", json::array()}};
  if (s.walls) j["walls"] = {{s.walls->min.x(), s.walls->min.y()}, {s.walls->max.x(), s.walls->max.y()}};
  for (const sim::Goal& g : s.goals) j["goals"].push_back({{"time", g.time}, {"pose", {g.pose.x, g.pose.y, g.pose.yaw}}});
  for (const sim::Obstacle& o : s.obstacles) {
    json ob{{"shape", sim::ToString(o.shape)}, {"xy", {o.xy.x(), o.xy.y()}}};
    if (o.shape == sim::ObstacleShape::kCylinder) {
      ob["radius"] = o.radius;
    } else {
      ob["size"] = {o.size.x(), o.size.y()};
      ob["yaw"] = o.yaw;
    }
    if (o.motion) {
      ob["waypoints"] = json::array();
      for (const Eigen::Vector2d& w : o.motion->waypoints) ob["waypoints"].push_back({w.x(), w.y()});
      ob["mode"] = sim::ToString(o.motion->mode);
    }
    j["obstacles"].push_back(std::move(ob));
  }
  return j;
}

void WriteArray(std::ofstream& out, const char* key, const std::vector<std::string>& items) {
  out << ",\n\"" << key << "\": [";
  for (std::size_t k = 0; k < items.size(); ++k) out << (k ? ",\n" : "\n") << items[k];
  out << "]";
}

}  // namespace

std::string CardPython() {
  const char* env = std::getenv("BIPEDNAV_PYTHON");
  if (env != nullptr && *env != '\0') return env;
  if (access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

Result<std::unique_ptr<RunCard>> RunCard::Create(const std::string& path, const sim::Scenario& scenario) {
  auto data = FindDataDir(ThisProcessDataDirInputs());
  if (!data) return MakeError("--card: " + data.error());
  const std::string script = (data->root / "tools" / "card" / "run_card.py").string();
  if (!fs::exists(script)) return MakeError("--card: the plotting script " + script + " is missing from the data folder");
  const std::string python = CardPython();
  if (RunProgram({python, "-c", "import matplotlib"}) != 0) {
    return MakeError("--card needs Python 3 with matplotlib (" + python +
                     " could not import it): apt-get install python3-matplotlib, or set BIPEDNAV_PYTHON");
  }
  return std::unique_ptr<RunCard>(new RunCard(path, python, script, scenario));
}

bool RunCard::Wants(std::size_t channel) const {
  return channel == Index(RunChannel::kStatus) || channel == Index(RunChannel::kTruePose) ||
         channel == Index(RunChannel::kEstimatedPose) || channel == Index(RunChannel::kGlobalMap) ||
         channel == Index(RunChannel::kObstacles) || channel == Index(RunChannel::kLog);
}

void RunCard::Publish(std::size_t channel, std::uint64_t /*time_ns*/, const std::string& payload) {
  if (channel == Index(RunChannel::kStatus)) status_.push_back(payload);
  else if (channel == Index(RunChannel::kTruePose)) truth_.push_back(payload);
  else if (channel == Index(RunChannel::kEstimatedPose)) estimate_.push_back(payload);
  else if (channel == Index(RunChannel::kGlobalMap)) global_map_ = payload;
  else if (channel == Index(RunChannel::kObstacles)) obstacles_ = payload;
  else if (channel == Index(RunChannel::kLog)) log_.push_back(payload);
}

Result<bool> RunCard::Write(const sim::RunMetrics& metrics) {
  const std::string data = Temp(path_, "data") + ".json";
  const std::string image = Temp(path_, "tmp") + ".png";
  {
    std::ofstream out(data);
    out << "{\"scenario\": " << ScenarioJson(scenario_).dump() << ",\n\"metrics\": " << sim::ToJson(metrics);
    WriteArray(out, "status", status_);
    WriteArray(out, "truth", truth_);
    WriteArray(out, "estimate", estimate_);
    WriteArray(out, "log", log_);
    out << ",\n\"global_map\": " << (global_map_.empty() ? "null" : global_map_);
    out << ",\n\"obstacles_at_end\": " << (obstacles_.empty() ? "null" : obstacles_) << "}\n";
    if (!out) {
      std::remove(data.c_str());
      return MakeError("--card " + path_ + ": cannot write the card's data next to it");
    }
  }
  const int code = RunProgram({python_, script_, data, image});
  std::remove(data.c_str());
  if (code != 0) {
    std::remove(image.c_str());
    return MakeError("--card " + path_ + ": " + script_ + " failed (exit " + std::to_string(code) + ")");
  }
  if (std::rename(image.c_str(), path_.c_str()) != 0) {
    std::remove(image.c_str());
    return MakeError("--card " + path_ + ": cannot move the card into place");
  }
  return true;
}

}  // namespace bipednav::cli
