// A sweep's plan: the manifest expanded into scenario files, parameter sets and runs, in a fixed
// order (scenarios in manifest order, a glob's files sorted; then parameter sets in grid order,
// the last key varying fastest; then seeds), so every process of a sweep (shards, resumes, Slurm
// array tasks) plans the same runs with the same indices.
//
// Generated worlds are written to OUT/scenarios/KIND/NAME.yaml (only when missing or different:
// shards planning at once write identical bytes). Every scenario file is loaded with the strict
// loader; names must be unique (results are paired by scenario name and seed).
// Family and difficulty of a run: a generator entry's; a glob's `family` if given; else, for a
// file named as `bipednav generate` names its worlds (KIND_dDDD_sS_III), KIND and DDD / 100;
// else the name of the file's folder (difficulty none).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/scenario/scenario.hpp"
#include "tools/sweep/manifest.hpp"

namespace bipednav::sweep {

struct ScenarioEntry {
  std::string path;               // the file to run (absolute)
  std::string recorded_file;      // results' scenario_file: relative to OUT when inside it, else absolute
  std::string family;
  std::optional<int> difficulty_pct;
  sim::Scenario scenario;
};

struct ParameterSet {
  nlohmann::json values = nlohmann::json::object();  // {"nav.max_vel_x": 0.4}, keys sorted
  std::string hash;                                    // ParametersHash(values)
};

struct PlannedRun {
  std::size_t index = 0;           // position in the whole plan
  std::size_t scenario = 0;        // into SweepPlan::scenarios
  std::size_t parameter_set = 0;   // into SweepPlan::parameter_sets
  std::uint64_t seed = 0;
  std::string id;                  // NAME-sSEED-pHASH8: file names of the run's log and metrics
};

struct SweepPlan {
  std::vector<ScenarioEntry> scenarios;
  std::vector<ParameterSet> parameter_sets;
  std::vector<PlannedRun> runs;
};

/// Expands the manifest (writing generated worlds under `out_dir`); errors name the file.
Result<SweepPlan> PlanSweep(const SweepManifest& manifest, const std::filesystem::path& out_dir);

/// 16 hex digits of FNV-1a (64 bit) over the parameters' compact JSON with sorted keys.
std::string ParametersHash(const nlohmann::json& values);

/// The key under which a run is recorded and found again: scenario_file, seed, parameters_hash.
std::string RunKey(const std::string& scenario_file, std::uint64_t seed, const std::string& parameters_hash);

/// `--shard I/N` (1 <= I <= N) as {I, N}; an error says what is wrong.
Result<std::pair<int, int>> ParseShard(const std::string& text);

/// The runs of shard I of N: every N-th run of the plan, starting with run I - 1.
std::vector<PlannedRun> ShardRuns(const std::vector<PlannedRun>& runs, int shard, int shards);

}  // namespace bipednav::sweep
