// What a report says about a sweep: counts and Wilson 95 % rates overall, per family, per
// difficulty (overall and per family), per parameter set; the BARN-style score; distributions of
// time, path length, clearance and time over optimal; the worst runs; and, against a second
// sweep, paired differences per family with McNemar's exact test on success. Built only from
// the runs' simulated outcomes (no wall-clock numbers), so the same runs give the same summary
// however they were ordered, sharded or merged.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "tools/report/run_row.hpp"
#include "tools/report/statistics.hpp"

namespace bipednav::report {

struct Distribution {
  int n = 0;
  double min = NAN, p10 = NAN, median = NAN, p90 = NAN, max = NAN, mean = NAN;
};
Distribution Describe(const std::vector<double>& values);

struct GroupStats {
  std::string label;  // "all", a family, "0.5", "forest 0.5", a parameters label
  std::string hash;   // parameter sets: the parameters hash
  nlohmann::json parameters = nullptr;  // parameter sets: the values
  int runs = 0, succeeded = 0, collisions = 0, timeouts = 0, failed = 0, crashed = 0;
  Proportion success, collision, timeout;
  int scored = 0;               // runs with an optimal time
  double score_mean = NAN;      // BARN-style, over scored runs
  Distribution sim_time_s;      // succeeded runs
  Distribution path_length_m;   // succeeded runs
  Distribution min_clearance_m; // runs with metrics
  Distribution time_over_optimal;  // succeeded runs with an optimal time
  std::vector<double> scores;   // per scored run (for plots)
};

GroupStats Aggregate(const std::string& label, const std::vector<const RunRow*>& rows);

/// One family (or "all") of a paired comparison; "here" is the report's sweep, "there" --against.
struct PairedGroup {
  std::string label;
  int pairs = 0;
  int both = 0, here_only = 0, there_only = 0, neither = 0;  // success in ...
  Proportion here, there;
  double difference = 0.0;  // here.value - there.value
  double mcnemar_p = 1.0;
  Distribution time_change_s;  // here - there, pairs where both succeeded
};

struct Comparison {
  std::string against;   // the other sweep's folder as given
  std::string paired_by; // "scenario, seed and parameter set" or "scenario and seed"
  int unpaired_here = 0, unpaired_there = 0;
  PairedGroup all;
  std::vector<PairedGroup> families;
};

/// Pairs runs by scenario, seed and parameters hash when the sweeps share a parameter set, else
/// (each sweep with one parameter set) by scenario and seed; an error when neither works.
Result<Comparison> Compare(const std::vector<RunRow>& here, const std::vector<RunRow>& there, const std::string& against);

struct Summary {
  std::string name, description;
  std::optional<int> runs_planned;
  std::vector<std::string> revisions;
  GroupStats all;
  std::vector<GroupStats> families, difficulties, family_difficulties, parameter_sets;
  std::vector<RunRow> worst;  // at most kWorstRuns, worst first
  std::optional<Comparison> against;
};

inline constexpr std::size_t kWorstRuns = 10;

/// `sweep` is OUT/sweep.json (null when absent).
Summary Summarize(const std::vector<RunRow>& rows, const nlohmann::json& sweep);

/// "0.5" for a difficulty.
std::string DifficultyLabel(double difficulty);

}  // namespace bipednav::report
