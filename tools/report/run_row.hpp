// One recorded run as the report reads it from its results line (tools/sweep/results_file.hpp),
// and its BARN-style score (Perille et al. 2020, the BARN challenge's metric with the clip of
// issue 15): score = success * t_opt / clip(t, 2 t_opt, 8 t_opt), t the run's sim time to
// success and t_opt = optimal route length / max_vel_x (the A* route on the ground-truth
// occupancy, written by the sweep). In [0, 0.5]; 0 for a failed run; none without a route.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace bipednav::report {

/// What happened, from the run's metrics; "crashed" when it wrote none (a signal, bad input, a
/// run that ignored the sweep's SIGTERM at its time limit). A run stopped at its time limit
/// writes its metrics as failed.
enum class Outcome { kSucceeded, kCollision, kTimeout, kFailed, kCrashed };
const char* ToString(Outcome outcome);

struct RunRow {
  std::string scenario;
  std::string scenario_file;        // as recorded (relative to the sweep folder, or absolute)
  std::string family;
  std::optional<double> difficulty;
  std::uint64_t seed = 0;
  nlohmann::json parameters = nlohmann::json::object();
  std::string parameters_hash;
  std::string revision;
  int exit_code = 0;
  Outcome outcome = Outcome::kCrashed;
  std::string detail;               // the results line's error if any, else metrics.outcome_detail
  std::optional<double> sim_time_s, path_length_m, min_clearance_m;
  std::optional<double> optimal_time_s, optimal_path_length_m;
  std::optional<double> score;      // BARN-style, see above

  bool success() const { return outcome == Outcome::kSucceeded; }
};

/// The rows of results lines, sorted by scenario, seed and parameters hash (so every statistic
/// is the same however the lines were ordered or sharded).
std::vector<RunRow> ToRows(const std::vector<nlohmann::json>& lines);

/// BARN-style score of one run (see above); none when t_opt is unknown.
std::optional<double> BarnScore(bool success, std::optional<double> time_s, std::optional<double> optimal_time_s);

/// "nav.max_vel_x=0.4 nav.inflation_radius=0.5", or "defaults" for none.
std::string ParametersLabel(const nlohmann::json& parameters);

}  // namespace bipednav::report
