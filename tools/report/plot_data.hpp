// What the plot script (tools/report/plot_report.py) draws, as one JSON document: per family the
// rates with Wilson intervals, success against difficulty, the distributions' raw values, the
// parameter sets, the paired comparison, and a top-down sketch of each worst run's world (walls,
// obstacles at t = 0, people's paths, start, goals, the optimal route). Units: metres, seconds.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

#include "sim/reachability/scenario_route.hpp"
#include "sim/scenario/scenario.hpp"
#include "tools/report/summary.hpp"

namespace bipednav::report {

/// A world's sketch: {title, walls, obstacles: [{shape, xy, radius | size + yaw, path?}], start,
/// goals, route}.
nlohmann::json WorldSketch(const sim::Scenario& scenario, const std::optional<sim::ScenarioRoute>& route,
                           const std::string& title);

/// The plot script's input; `rows` are the runs (for per-run values), `worlds` the worst runs'
/// sketches in order (null where the scenario file could not be read).
nlohmann::json PlotData(const Summary& summary, const std::vector<RunRow>& rows, const std::vector<nlohmann::json>& worlds);

}  // namespace bipednav::report
