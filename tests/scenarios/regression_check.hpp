// Scenario regression: compares a run's metrics (docs/metrics.md) against a committed baseline
// with stated tolerances, and formats the comparison as a readable table.
//   success:        must hold when the baseline succeeded
//   collisions:     must not exceed the baseline's
//   sim_time_s:     at most max(1.25 x baseline, baseline + 5 s)
//   path_length_m:  at most max(1.25 x baseline, baseline + 1 m)
//   min_clearance:  at least baseline - 0.08 m
//   goals_reached:  at least the baseline's
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bipednav::regression {

struct CheckRow {
  std::string metric;
  std::string expected;  // the bound, in words
  std::string measured;
  bool ok = true;
};

std::vector<CheckRow> CompareMetrics(const nlohmann::json& baseline, const nlohmann::json& measured);
std::string FormatTable(const std::string& scenario, const std::vector<CheckRow>& rows);

}  // namespace bipednav::regression
