// The metrics of one run and their JSON form (docs/metrics.md, a contract: CI regression checks
// and outside tests read these keys). Units: seconds, metres, radians, milliseconds.
#pragma once

#include <map>
#include <string>

#include "nav/common/result.hpp"
#include "sim/metrics/pedestrian_metrics.hpp"
#include "sim/metrics/timing_stats.hpp"

namespace bipednav::sim {

enum class RunOutcome { kSucceeded, kCollision, kTimeout, kFailed };
const char* ToString(RunOutcome outcome);

struct LocalizationMetrics {
  std::string source = "loam";   // loam (proprioception fused with LOAM) | ground_truth
  double ate_rmse_m = 0.0;       // absolute trajectory error (planar), RMSE
  double final_drift_pct = 0.0;  // final position error / distance travelled * 100
  // The same run dead-reckoned on the proprioceptive odometry alone, for comparison.
  double odometry_only_drift_pct = 0.0;
  double degenerate_sweep_fraction = 0.0;  // LiDAR sweeps with a weakly constrained planar direction
  int rejected_fixes = 0;                  // LOAM fixes the filter's gate refused
};

struct RunMetrics {
  std::string scenario;
  std::uint64_t seed = 0;
  RunOutcome outcome = RunOutcome::kFailed;
  std::string outcome_detail;     // why, in words (extra key "outcome_detail")
  double sim_time_s = 0.0;
  int goals_reached = 0;
  double path_length_m = 0.0;
  double min_clearance_m = 0.0;
  int collisions = 0;
  int robot_at_fault = 0;     // collision episodes the robot walked into (sim/safety/social_metrics.hpp)
  int obstacle_at_fault = 0;  // the others: the robot stood still or moved away
  double final_xy_error_m = 0.0;
  double final_yaw_error_rad = 0.0;
  int replans = 0;
  int recoveries = 0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
  LocalizationMetrics localization;
  PedestrianMetrics pedestrians;
  std::map<std::string, TimingSummary> timing_ms;

  bool success() const { return outcome == RunOutcome::kSucceeded; }
};

/// The metrics as JSON text (every key of §3.3, plus "outcome_detail").
std::string ToJson(const RunMetrics& metrics);
/// Writes the JSON atomically (temporary file, then rename), so a reader never sees half a file.
Result<bool> WriteMetricsFile(const RunMetrics& metrics, const std::string& path);
/// One line for stdout when no metrics file is asked for.
std::string SummaryLine(const RunMetrics& metrics);

}  // namespace bipednav::sim
