#include "tests/scenarios/regression_check.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace bipednav::regression {
namespace {

std::string Num(double x) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << x;
  return s.str();
}

double Get(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0;
}

}  // namespace

std::vector<CheckRow> CompareMetrics(const nlohmann::json& b, const nlohmann::json& m) {
  std::vector<CheckRow> rows;
  const bool base_ok = b.value("success", false), ok = m.value("success", false);
  rows.push_back({"outcome", base_ok ? "succeeded" : "(any)", m.value("outcome", std::string("?")) + " " + m.value("outcome_detail", std::string()),
                  !base_ok || ok});
  const double t = Get(b, "sim_time_s");
  const double t_max = std::max(1.25 * t, t + 5.0);
  rows.push_back({"sim_time_s", "<= " + Num(t_max), Num(Get(m, "sim_time_s")), Get(m, "sim_time_s") <= t_max});
  const double p = Get(b, "path_length_m");
  const double p_max = std::max(1.25 * p, p + 1.0);
  rows.push_back({"path_length_m", "<= " + Num(p_max), Num(Get(m, "path_length_m")), Get(m, "path_length_m") <= p_max});
  const double c = Get(b, "min_clearance_m");
  rows.push_back({"min_clearance_m", ">= " + Num(c - 0.08), Num(Get(m, "min_clearance_m")), Get(m, "min_clearance_m") >= c - 0.08});
  rows.push_back({"collisions", "<= " + Num(Get(b, "collisions")), Num(Get(m, "collisions")), Get(m, "collisions") <= Get(b, "collisions")});
  rows.push_back({"goals_reached", ">= " + Num(Get(b, "goals_reached")), Num(Get(m, "goals_reached")),
                  Get(m, "goals_reached") >= Get(b, "goals_reached")});
  return rows;
}

std::string FormatTable(const std::string& scenario, const std::vector<CheckRow>& rows) {
  std::ostringstream s;
  s << "scenario " << scenario << "\n";
  s << std::left << std::setw(18) << "metric" << std::setw(16) << "expected" << std::setw(40) << "measured" << "result\n";
  for (const CheckRow& r : rows) {
    s << std::left << std::setw(18) << r.metric << std::setw(16) << r.expected << std::setw(40) << r.measured.substr(0, 39)
      << (r.ok ? "ok" : "REGRESSION") << "\n";
  }
  return s.str();
}

}  // namespace bipednav::regression
