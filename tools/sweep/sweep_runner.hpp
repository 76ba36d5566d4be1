// Runs a sweep's runs (all of the plan, or one shard) as child processes of the same program
// (`bipednav run FILE --seed S --set KEY=VALUE ... --metrics OUT/runs/ID.metrics.json
// --no-progress --threads T`, output in OUT/runs/ID.log) and appends one results line per
// finished run (results_file.hpp). Resumable: a run whose key (scenario_file, seed,
// parameters_hash) is in any results file of OUT is skipped; a run that was interrupted left no
// line and runs again. OUT/sweep.json describes the sweep (name, manifest text, runs planned,
// revision) for the report.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

#include "nav/common/result.hpp"
#include "tools/sweep/manifest.hpp"
#include "tools/sweep/run_plan.hpp"

namespace bipednav::sweep {

struct SweepRunOptions {
  std::filesystem::path out_dir;
  int shard = 0, shards = 0;          // shards 0: the whole plan into OUT/results.jsonl
  int jobs = 1;                       // runs at once
  int threads_per_run = 1;            // `run --threads`
  double run_timeout_s = 0.0;         // wall limit per run; <= 0: 120 s + 10 x the scenario's duration
  std::string program;                // what to spawn (/proc/self/exe)
  std::string revision;               // BuildRevision()
  bool live_progress = false;         // the in-place bar (stderr is a terminal)
  /// The effective nav.max_vel_x (m/s) of a run: scenario overrides, then the parameter set.
  std::function<double(const sim::Scenario&, const nlohmann::json& parameters)> max_speed;
};

struct SweepRunSummary {
  int planned = 0;       // runs in this shard (or the plan)
  int skipped = 0;       // already recorded
  int recorded = 0;      // recorded now
  int succeeded = 0;     // of those, metrics.success
  int not_started = 0;   // could not be started or recorded (named on `err`)
  bool interrupted = false;
};

/// Runs what is not yet recorded; progress and per-run lines to `err`.
Result<SweepRunSummary> RunSweep(const SweepManifest& manifest, const SweepPlan& plan, const SweepRunOptions& options,
                                 std::ostream& err);

/// The command line that reproduces a run (for reports): bipednav run FILE --seed S --set ...
std::string ReproduceCommand(const std::string& scenario_file, std::uint64_t seed, const nlohmann::json& parameters);

}  // namespace bipednav::sweep
