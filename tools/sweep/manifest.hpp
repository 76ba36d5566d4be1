// The sweep manifest (docs/experiments.md): which scenarios, seeds and parameter grid a sweep runs.
// YAML, validated as strictly as scenario files: every problem is reported as
// `FILE:LINE: KEY.PATH: what is wrong`, unknown and duplicated keys included.
//
//   name: forest_vs_speed            # required, [a-z0-9_]+
//   description: free text           # optional
//   scenarios:                       # required, at least one entry, each one of
//     - "scenarios/*.yaml"           #   a glob, relative to the manifest's folder or absolute
//     - {glob: "more/*.yaml", family: paper}   #   a glob whose files are reported as `family`
//     - {generate: forest, count: 20, seed: 1, difficulty: [0.2, 0.5, 0.8]}
//                                    #   generated worlds: count >= 1, seed >= 0 (default 0),
//                                    #   difficulty a number or a list in [0, 1] (default 0.5)
//   seeds: [1, 2, 3]                 # optional: each scenario runs once per seed (overriding
//                                    #   its own); absent: once, with the scenario's own seed
//   parameters:                      # optional grid: every combination is one parameter set
//     nav.max_vel_x: [0.4, 0.6]      #   key: a `bipednav config` key under nav. or sensors.;
//     sensors.depth.width: 212       #   value: a list of scalars or one scalar
//
// A glob must match at least one file; seeds and a key's values must not repeat. The file is read
// under the scenario file's limits (sim/input: a regular file of at most 1 MiB, YAML bounded in
// depth, nodes, scalar length and tags) and the list limits below.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/input/yaml_reader.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/worldgen/world_family.hpp"

namespace bipednav::sweep {

inline constexpr std::size_t kMaxManifestFileBytes = sim::kMaxScenarioFileBytes;
inline constexpr std::size_t kMaxScenarioSources = 1000;   // entries of `scenarios`
inline constexpr std::size_t kMaxPatternChars = 4096;      // one glob (PATH_MAX)
inline constexpr std::int64_t kMaxGeneratedCount = 100000; // `count` of one generator entry
inline constexpr std::size_t kMaxDifficulties = 101;       // 0, 0.01, ..., 1
inline constexpr std::size_t kMaxSeeds = 10000;
inline constexpr std::size_t kMaxParameterValues = 1000;   // values of one key
inline constexpr std::size_t kMaxParameterSets = 10000;    // combinations of the grid

/// `scenarios[i]` as a glob (string or {glob, family}).
struct GlobSource {
  std::string pattern;  // as written
  std::string family;   // empty: from the file (see run_plan.hpp)
};

/// `scenarios[i]` as {generate, count, seed, difficulty}.
struct GenerateSource {
  sim::WorldFamily family = sim::WorldFamily::kForest;
  int count = 1;
  std::uint64_t seed = 0;
  std::vector<int> difficulty_pct{50};  // hundredths, in the order written
};

struct ScenarioSource {
  int line = 0;  // where it is written in the manifest
  bool generated = false;
  GlobSource glob;
  GenerateSource generate;
};

/// One parameter of the grid and its values (JSON: numbers, true/false, text).
struct ParameterAxis {
  std::string key;                        // "nav.max_vel_x"
  std::vector<nlohmann::json> values;     // at least one
};

struct SweepManifest {
  std::string name;
  std::string description;
  std::filesystem::path file;    // the manifest, absolute
  std::filesystem::path folder;  // its folder: globs are relative to it
  std::string text;              // the file as read
  std::vector<ScenarioSource> scenarios;
  std::vector<std::uint64_t> seeds;  // empty: each scenario's own seed
  std::vector<ParameterAxis> parameters;
};

/// Checks one parameter value (a scalar of the manifest) for `key`, reporting what is wrong on
/// `diag` at the value's path and line (e.g. "unknown parameter", "expected a number, got
/// 'fast'"). The sweep command checks against the run's parameter table (tools/cli/parameters.hpp),
/// read by the same strict readers as a scenario's nav:/sensors: sections.
using ParameterCheck =
    std::function<void(const std::string& key, const sim::yaml::Field& value, sim::yaml::Diagnostics& diag)>;

/// Reads and validates a manifest; the error holds every problem, one per line.
Result<SweepManifest> LoadManifest(const std::string& path, const ParameterCheck& check);

/// The files a glob matches (relative patterns from `folder`), sorted; empty when none.
std::vector<std::string> ExpandGlob(const std::filesystem::path& folder, const std::string& pattern);

/// The text of a parameter value as `run --set KEY=VALUE` takes it (0.4, true, loam).
std::string ParameterText(const nlohmann::json& value);

}  // namespace bipednav::sweep
