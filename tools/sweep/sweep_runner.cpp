#include "tools/sweep/sweep_runner.hpp"

#include <cmath>
#include <deque>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "sim/reachability/scenario_route.hpp"
#include "tools/os/atomic_file.hpp"
#include "tools/sweep/process_pool.hpp"
#include "tools/sweep/progress_display.hpp"
#include "tools/sweep/results_file.hpp"

namespace bipednav::sweep {
namespace {

namespace fs = std::filesystem;

nlohmann::json Nullable(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

/// The last `count` lines of a log (what a crashed run said last).
std::string LogTail(const std::string& path, std::size_t count) {
  std::ifstream in(path);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    if (lines.size() > count) lines.pop_front();
  }
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

/// The metrics a run wrote, or null.
nlohmann::json ReadMetrics(const fs::path& path) {
  auto text = os::ReadFile(path.string());
  if (!text) return nullptr;
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  return j.is_object() ? j : nlohmann::json(nullptr);
}

std::string Shell(const std::string& word) {
  if (word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./=:-+,") ==
      std::string::npos) {
    return word;
  }
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void WriteSweepDescription(const SweepManifest& m, const SweepPlan& plan, const SweepRunOptions& o, std::ostream& err) {
  nlohmann::ordered_json j;
  j["name"] = m.name;
  j["description"] = m.description;
  j["manifest"] = m.file.string();
  j["manifest_text"] = m.text;
  j["runs_planned"] = plan.runs.size();
  j["scenarios"] = plan.scenarios.size();
  j["parameter_sets"] = plan.parameter_sets.size();
  j["revision"] = o.revision;
  const std::string path = (o.out_dir / "sweep.json").string();
  auto existing = os::ReadFile(path);
  if (existing) {
    const nlohmann::json old = nlohmann::json::parse(*existing, nullptr, false);
    if (old.is_object() && old.value("manifest_text", "") != m.text) {
      err << "bipednav sweep: note: " << path << " was written for another version of the manifest; the runs "
          << "recorded so far stay and count in reports\n";
    }
  }
  if (auto written = os::WriteFileAtomically(path, j.dump(2) + "\n"); !written) err << "bipednav sweep: " << written.error() << "\n";
}

}  // namespace

std::string ReproduceCommand(const std::string& scenario_file, std::uint64_t seed, const nlohmann::json& parameters) {
  std::string cmd = "bipednav run " + Shell(scenario_file) + " --seed " + std::to_string(seed);
  for (const auto& [key, value] : parameters.items()) cmd += " --set " + Shell(key + "=" + ParameterText(value));
  return cmd;
}

Result<SweepRunSummary> RunSweep(const SweepManifest& manifest, const SweepPlan& plan, const SweepRunOptions& o,
                                 std::ostream& err) {
  WriteSweepDescription(manifest, plan, o, err);
  const std::vector<PlannedRun> mine = o.shards > 0 ? ShardRuns(plan.runs, o.shard, o.shards) : plan.runs;
  std::set<std::string> done;
  const ResultLines recorded = ReadResults(o.out_dir);
  for (const std::string& w : recorded.warnings) err << "bipednav sweep: warning: " << w << "\n";
  for (const nlohmann::json& line : recorded.runs) done.insert(RunKeyOf(line));

  SweepRunSummary summary;
  summary.planned = static_cast<int>(mine.size());
  std::vector<PlannedRun> todo;
  for (const PlannedRun& run : mine) {
    const ScenarioEntry& e = plan.scenarios[run.scenario];
    if (done.count(RunKey(e.recorded_file, run.seed, plan.parameter_sets[run.parameter_set].hash)) > 0) {
      ++summary.skipped;
    } else {
      todo.push_back(run);
    }
  }
  if (summary.skipped > 0) err << "bipednav sweep: " << summary.skipped << " of " << mine.size() << " runs already recorded; skipped\n";

  const fs::path runs_dir = o.out_dir / "runs";
  std::vector<ChildSpec> specs;
  for (const PlannedRun& run : todo) {
    const ScenarioEntry& e = plan.scenarios[run.scenario];
    const fs::path metrics = runs_dir / (run.id + ".metrics.json");
    std::error_code ec;
    fs::create_directories(runs_dir, ec);
    fs::remove(metrics, ec);  // never pick up a file an interrupted attempt left
    ChildSpec spec;
    spec.argv = {"bipednav", "run", e.path, "--seed", std::to_string(run.seed), "--metrics", metrics.string(),
                 "--no-progress", "--threads", std::to_string(o.threads_per_run)};
    for (const auto& [key, value] : plan.parameter_sets[run.parameter_set].values.items()) {
      spec.argv.push_back("--set");
      spec.argv.push_back(key + "=" + ParameterText(value));
    }
    spec.log_path = (runs_dir / (run.id + ".log")).string();
    spec.time_limit_s = o.run_timeout_s > 0.0 ? o.run_timeout_s : 120.0 + 10.0 * e.scenario.duration;
    specs.push_back(spec);
  }

  const fs::path results = ResultsPath(o.out_dir, o.shard, o.shards);
  std::map<std::size_t, std::optional<double>> route_cache;  // scenario -> optimal route length
  ProgressDisplay progress(err, static_cast<int>(todo.size()), o.live_progress);
  auto on_done = [&](const ChildResult& r) {
    const PlannedRun& run = todo[r.index];
    const ScenarioEntry& e = plan.scenarios[run.scenario];
    const ParameterSet& p = plan.parameter_sets[run.parameter_set];
    if (!r.spawn_error.empty()) {
      ++summary.not_started;
      progress.Finished(true, run.id + ": not started: " + r.spawn_error);
      return;
    }
    auto cached = route_cache.find(run.scenario);
    if (cached == route_cache.end()) {
      auto route = sim::FindScenarioRoute(e.scenario);
      cached = route_cache.emplace(run.scenario, route ? std::optional<double>(route->length_m) : std::nullopt).first;
    }
    const double optimal = cached->second.value_or(NAN);
    const double speed = o.max_speed ? o.max_speed(e.scenario, p.values) : NAN;
    const fs::path metrics_path = runs_dir / (run.id + ".metrics.json");
    nlohmann::ordered_json line;
    line["scenario"] = e.scenario.name;
    line["scenario_file"] = e.recorded_file;
    line["family"] = e.family;
    line["difficulty"] = e.difficulty_pct ? nlohmann::json(*e.difficulty_pct / 100.0) : nlohmann::json(nullptr);
    line["seed"] = run.seed;
    line["parameters"] = p.values;
    line["parameters_hash"] = p.hash;
    line["revision"] = o.revision;
    line["exit_code"] = r.exit_code;
    line["metrics"] = ReadMetrics(metrics_path);
    line["optimal_path_length_m"] = Nullable(optimal);
    line["optimal_time_s"] = Nullable(optimal / speed);
    line["wall_time_s"] = r.wall_time_s;
    if (r.signal != 0) line["signal"] = SignalName(r.signal);
    std::string what;
    if (r.timed_out) {
      // SIGTERM first: the run then ends as failed with its metrics written; SIGKILL 5 s later.
      what = "stopped at the run's time limit of " + std::to_string(static_cast<int>(specs[r.index].time_limit_s)) + " s";
    } else if (r.signal != 0) {
      what = "ended by " + SignalName(r.signal);
    } else if (line["metrics"].is_null()) {
      what = "wrote no metrics (exit status " + std::to_string(r.exit_code) + ")";
    }
    if (!what.empty()) line["error"] = what + "; its log ends: " + LogTail(specs[r.index].log_path, 5);
    auto appended = os::AppendLine(results.string(), line.dump());
    if (!appended) {
      ++summary.not_started;
      progress.Finished(true, run.id + ": " + appended.error());
      return;
    }
    std::error_code ec;
    fs::remove(metrics_path, ec);
    ++summary.recorded;
    const nlohmann::json& m = line["metrics"];
    const bool ok = m.is_object() && m.value("success", false);
    summary.succeeded += ok ? 1 : 0;
    std::ostringstream text;
    text << run.id << ": ";
    if (m.is_object()) {
      text << m.value("outcome", std::string("?")) << " at t = " << m.value("sim_time_s", 0.0) << " s";
    } else {
      text << what;
    }
    text << " (" << ProgressDisplay::Clock(r.wall_time_s) << " wall)";
    progress.Finished(!ok, text.str());
  };
  summary.interrupted = !RunPool(PoolOptions{o.program, o.jobs}, specs, on_done, [&](int n) { progress.Tick(n); });
  progress.Close();
  return summary;
}

}  // namespace bipednav::sweep
