#include "tools/report/run_row.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "tools/sweep/manifest.hpp"

namespace bipednav::report {
namespace {

std::optional<double> Number(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nullopt;
  const double v = j[key].get<double>();
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::string Text(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

Outcome OutcomeOf(const nlohmann::json& metrics) {
  const std::string o = Text(metrics, "outcome");
  if (o == "succeeded") return Outcome::kSucceeded;
  if (o == "collision") return Outcome::kCollision;
  if (o == "timeout") return Outcome::kTimeout;
  if (o == "failed") return Outcome::kFailed;
  return Outcome::kCrashed;
}

}  // namespace

const char* ToString(Outcome o) {
  switch (o) {
    case Outcome::kSucceeded: return "succeeded";
    case Outcome::kCollision: return "collision";
    case Outcome::kTimeout: return "timeout";
    case Outcome::kFailed: return "failed";
    case Outcome::kCrashed: return "crashed";
  }
  return "crashed";
}

std::optional<double> BarnScore(bool success, std::optional<double> t, std::optional<double> t_opt) {
  if (!t_opt || *t_opt <= 0.0) return std::nullopt;
  if (!success || !t) return 0.0;
  return *t_opt / std::clamp(*t, 2.0 * *t_opt, 8.0 * *t_opt);
}

std::string ParametersLabel(const nlohmann::json& parameters) {
  std::string label;
  for (const auto& [key, value] : parameters.items()) {
    label += (label.empty() ? "" : " ") + key + "=" + sweep::ParameterText(value);
  }
  return label.empty() ? "defaults" : label;
}

std::vector<RunRow> ToRows(const std::vector<nlohmann::json>& lines) {
  std::vector<RunRow> rows;
  for (const nlohmann::json& line : lines) {
    RunRow r;
    r.scenario = Text(line, "scenario");
    r.scenario_file = Text(line, "scenario_file");
    r.family = Text(line, "family");
    if (r.family.empty()) r.family = "other";
    r.difficulty = Number(line, "difficulty");
    r.seed = line.value("seed", std::uint64_t{0});
    if (line.contains("parameters") && line["parameters"].is_object()) r.parameters = line["parameters"];
    r.parameters_hash = Text(line, "parameters_hash");
    r.revision = Text(line, "revision");
    r.exit_code = line.contains("exit_code") && line["exit_code"].is_number_integer() ? line["exit_code"].get<int>() : -1;
    const nlohmann::json metrics = line.contains("metrics") ? line["metrics"] : nlohmann::json(nullptr);
    r.outcome = metrics.is_object() ? OutcomeOf(metrics) : Outcome::kCrashed;
    // The sweep's error (a time limit, a signal) says more than the metrics of a stopped run.
    r.detail = !Text(line, "error").empty() || !metrics.is_object() ? Text(line, "error") : Text(metrics, "outcome_detail");
    r.sim_time_s = Number(metrics, "sim_time_s");
    r.path_length_m = Number(metrics, "path_length_m");
    r.min_clearance_m = Number(metrics, "min_clearance_m");
    r.optimal_time_s = Number(line, "optimal_time_s");
    r.optimal_path_length_m = Number(line, "optimal_path_length_m");
    r.score = BarnScore(r.success(), r.sim_time_s, r.optimal_time_s);
    rows.push_back(std::move(r));
  }
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) {
    return std::tie(a.scenario, a.seed, a.parameters_hash, a.scenario_file) <
           std::tie(b.scenario, b.seed, b.parameters_hash, b.scenario_file);
  });
  return rows;
}

}  // namespace bipednav::report
