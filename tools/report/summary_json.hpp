// REPORT/summary.json: the Summary as JSON (docs/experiments.md lists the keys). Top level: name,
// description, runs_planned, revisions, runs, succeeded, collisions, timeouts, failed, crashed,
// success_rate / collision_rate / timeout_rate ({value, lower, upper, successes, trials}: Wilson
// 95 %), barn_score ({mean, runs}), distributions; the same group object under families,
// difficulties, family_difficulties and parameter_sets (keyed by label or hash); worst_runs; and
// against (paired comparison) when given. NaN and missing numbers are null.
#pragma once

#include <nlohmann/json.hpp>

#include "tools/report/summary.hpp"

namespace bipednav::report {

nlohmann::ordered_json SummaryJson(const Summary& summary);

/// The reproduce command of a run; relative scenario files are joined to `sweep_dir`.
std::string RunCommand(const RunRow& run, const std::string& sweep_dir);

}  // namespace bipednav::report
