#include "sim/metrics/run_metrics.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace bipednav::sim {
namespace {

// JSON has no infinity or NaN: a metric that never got a value is written as null.
nlohmann::json Number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

}  // namespace

const char* ToString(RunOutcome o) {
  switch (o) {
    case RunOutcome::kSucceeded: return "succeeded";
    case RunOutcome::kCollision: return "collision";
    case RunOutcome::kTimeout: return "timeout";
    case RunOutcome::kFailed: return "failed";
  }
  return "failed";
}

std::string ToJson(const RunMetrics& m) {
  nlohmann::ordered_json j;
  j["scenario"] = m.scenario;
  j["seed"] = m.seed;
  j["outcome"] = ToString(m.outcome);
  j["outcome_detail"] = m.outcome_detail;
  j["success"] = m.success();
  j["sim_time_s"] = Number(m.sim_time_s);
  j["goals_reached"] = m.goals_reached;
  j["path_length_m"] = Number(m.path_length_m);
  j["min_clearance_m"] = Number(m.min_clearance_m);
  j["collisions"] = m.collisions;
  j["robot_at_fault"] = m.robot_at_fault;
  j["obstacle_at_fault"] = m.obstacle_at_fault;
  j["final_xy_error_m"] = Number(m.final_xy_error_m);
  j["final_yaw_error_rad"] = Number(m.final_yaw_error_rad);
  j["replans"] = m.replans;
  j["recoveries"] = m.recoveries;
  j["wall_time_s"] = Number(m.wall_time_s);
  j["real_time_factor"] = Number(m.real_time_factor);
  j["localization"] = {{"source", m.localization.source},
                       {"ate_rmse_m", Number(m.localization.ate_rmse_m)},
                       {"final_drift_pct", Number(m.localization.final_drift_pct)},
                       {"odometry_only_drift_pct", Number(m.localization.odometry_only_drift_pct)},
                       {"degenerate_sweep_fraction", Number(m.localization.degenerate_sweep_fraction)},
                       {"rejected_fixes", m.localization.rejected_fixes}};
  j["pedestrians"] = {{"count", m.pedestrians.count},
                      {"min_distance_m", Number(m.pedestrians.min_distance_m)},
                      {"min_time_to_collision_s", Number(m.pedestrians.min_time_to_collision_s)},
                      {"time_in_intimate_space_s", Number(m.pedestrians.time_in_intimate_space_s)},
                      {"time_in_personal_space_s", Number(m.pedestrians.time_in_personal_space_s)},
                      {"time_stopped_s", Number(m.pedestrians.time_stopped_s)}};
  nlohmann::ordered_json timing = nlohmann::ordered_json::object();
  for (const auto& [stage, s] : m.timing_ms) {
    timing[stage] = {{"mean", s.mean}, {"p50", s.p50}, {"p99", s.p99}, {"max", s.max}, {"count", s.count}};
  }
  j["timing_ms"] = timing;
  return j.dump(2) + "\n";
}

Result<bool> WriteMetricsFile(const RunMetrics& m, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) return MakeError(path + ": cannot write the metrics file");
    out << ToJson(m);
    if (!out.good()) return MakeError(path + ": error while writing the metrics file");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return MakeError(path + ": cannot move the metrics file into place");
  return true;
}

std::string SummaryLine(const RunMetrics& m) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << m.scenario << ": " << ToString(m.outcome) << " at t=" << m.sim_time_s << " s, goals " << m.goals_reached
    << ", path " << m.path_length_m << " m, min clearance " << m.min_clearance_m << " m, collisions " << m.collisions
    << ", replans " << m.replans << ", recoveries " << m.recoveries << ", RTF " << m.real_time_factor;
  if (!m.outcome_detail.empty() && m.outcome != RunOutcome::kSucceeded) s << " (" << m.outcome_detail << ")";
  return s.str();
}

}  // namespace bipednav::sim
