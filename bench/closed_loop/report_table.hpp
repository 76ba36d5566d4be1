// Markdown tables of the closed-loop benchmark (closed_loop_bench.cpp) and the medians behind
// them. Units: ms per simulated second for stages, ms per 5 ms step for the forest series.
#pragma once

#include <string>
#include <vector>

#include "bench/closed_loop/measurements.hpp"

namespace bipednav::bench {

/// Field-wise median of repeated records (the outcome of the first).
RunRecord Median(const std::vector<RunRecord>& records);

/// Rows: each stage, the rest of the loop, total; real-time factor, CPU s per sim s, peak RSS.
std::string StageTable(const std::vector<std::string>& columns, const std::vector<RunRecord>& records);
/// Rows: tree counts; per column the closed loop's sensor wall ms per step and real-time factor,
/// and the sensors-alone CPU ms per step; last row the ratio of the largest forest's sensor cost
/// per step to the smallest's.
std::string ForestTable(const std::vector<int>& counts, const std::vector<std::string>& columns,
                        const std::vector<std::vector<RunRecord>>& rows, const std::vector<std::vector<RunRecord>>& alone);
/// Per column: real-time factor of the simulation alone at default and native sensor settings.
std::string SensorRateTable(const std::vector<std::string>& columns, const std::vector<RunRecord>& defaults,
                            const std::vector<RunRecord>& natives);
/// Rows: scenarios and their median; cells: real-time factor and outcome; then the same as sim
/// seconds per CPU second.
std::string ScenarioTable(const std::vector<std::string>& scenarios, const std::vector<std::string>& columns,
                          const std::vector<std::vector<RunRecord>>& rows);

}  // namespace bipednav::bench
