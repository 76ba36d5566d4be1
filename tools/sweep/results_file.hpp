// Where a sweep's results live and how they are read back (docs/experiments.md).
//
// One JSON object per line, one line per finished run, appended atomically (os::AppendLine):
//   OUT/results.jsonl                  a sweep without --shard
//   OUT/shards/results-I-of-N.jsonl    shard I of N (Slurm array tasks, or by hand)
// Keys of a line: scenario, scenario_file, family, difficulty (number or null), seed, parameters
// (object), parameters_hash, revision, exit_code, metrics (the run's metrics object, null when
// the run wrote none), optimal_path_length_m and optimal_time_s (null when no route), wall_time_s,
// and for runs that did not exit normally signal (e.g. "SIGKILL") and error (what happened).
// Readers take every file above; a line that is not a JSON object (a writer killed mid-line) is
// skipped with a warning; a run recorded twice counts once (the first line).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace bipednav::sweep {

/// OUT/results.jsonl, or OUT/shards/results-I-of-N.jsonl when shards > 0.
std::filesystem::path ResultsPath(const std::filesystem::path& out_dir, int shard, int shards);

struct ResultLines {
  std::vector<nlohmann::json> runs;   // one per recorded run, files in name order
  std::vector<std::string> warnings;  // "FILE:LINE: ..." for skipped lines
  std::vector<std::string> files;     // the files read
};

/// Reads every results file of `out_dir`, dropping repeated runs (same RunKey).
ResultLines ReadResults(const std::filesystem::path& out_dir);

/// RunKey (run_plan.hpp) of a results line; empty when the line lacks the keys.
std::string RunKeyOf(const nlohmann::json& line);

}  // namespace bipednav::sweep
