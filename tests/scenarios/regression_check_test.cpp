// The regression comparison itself: a run within the bounds passes; each kind of regression is
// flagged (lost success, slower, longer path, less clearance, a collision).
#include <gtest/gtest.h>

#include "tests/scenarios/regression_check.hpp"

namespace bipednav::regression {
namespace {

nlohmann::json Base() {
  return {{"success", true}, {"outcome", "succeeded"}, {"sim_time_s", 40.0}, {"path_length_m", 12.0},
          {"min_clearance_m", 0.2}, {"collisions", 0}, {"goals_reached", 2}};
}

bool AllOk(const std::vector<CheckRow>& rows) {
  for (const auto& r : rows) {
    if (!r.ok) return false;
  }
  return true;
}

TEST(RegressionCheck, SameMetricsPass) { EXPECT_TRUE(AllOk(CompareMetrics(Base(), Base()))); }

TEST(RegressionCheck, EachRegressionIsFlagged) {
  const std::pair<const char*, nlohmann::json> cases[] = {
      {"success", false}, {"sim_time_s", 51.0}, {"path_length_m", 15.1}, {"min_clearance_m", 0.11},
      {"collisions", 1}, {"goals_reached", 1}};
  for (const auto& [key, value] : cases) {
    nlohmann::json m = Base();
    m[key] = value;
    EXPECT_FALSE(AllOk(CompareMetrics(Base(), m))) << key;
  }
  nlohmann::json within = Base();
  within["sim_time_s"] = 49.0;
  within["path_length_m"] = 14.9;
  within["min_clearance_m"] = 0.13;
  EXPECT_TRUE(AllOk(CompareMetrics(Base(), within)));
  EXPECT_NE(FormatTable("x", CompareMetrics(Base(), Base())).find("sim_time_s"), std::string::npos);
}

}  // namespace
}  // namespace bipednav::regression
