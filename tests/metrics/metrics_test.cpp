// Metrics file: every contract key of docs/metrics.md with the right type; percentiles by
// nearest rank against hand-computed values; non-finite numbers become null, never invalid JSON.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <limits>
#include <thread>
#include <nlohmann/json.hpp>

#include "sim/metrics/run_metrics.hpp"

namespace bipednav::sim {
namespace {

TEST(TimingStats, NearestRankPercentiles) {
  TimingStats t;
  for (int i = 1; i <= 200; ++i) t.Add("stage", i);
  const TimingSummary s = t.Summaries().at("stage");
  EXPECT_EQ(s.count, 200);
  EXPECT_DOUBLE_EQ(s.mean, 100.5);
  EXPECT_DOUBLE_EQ(s.p50, 100.0);
  EXPECT_DOUBLE_EQ(s.p99, 198.0);
  EXPECT_DOUBLE_EQ(s.max, 200.0);
}

// The one stage timer (nav/common/stage_timer.hpp): one sample per timed scope, bounded by a clock
// read around it (lower bound: the scope sleeps 2 ms), none without a list; TimingStats takes the list.
TEST(StageTimer, OneSamplePerTimedScopeNoneWithoutAList) {
  using Clock = std::chrono::steady_clock;
  StageTimings timings;
  const Clock::time_point outer_start = Clock::now();
  {
    const StageTimer timer(&timings, "filtering");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const double outer_ms = std::chrono::duration<double, std::milli>(Clock::now() - outer_start).count();
  { const StageTimer untimed(nullptr, "segmentation"); }
  ASSERT_EQ(timings.size(), 1u);
  EXPECT_EQ(timings[0].stage, "filtering");
  EXPECT_GE(timings[0].ms, 2.0);
  EXPECT_LE(timings[0].ms, outer_ms);
  TimingStats stats;
  stats.Add(timings);
  const auto summaries = stats.Summaries();
  ASSERT_EQ(summaries.size(), 1u);
  EXPECT_EQ(summaries.at("filtering").count, 1);
  EXPECT_DOUBLE_EQ(summaries.at("filtering").max, timings[0].ms);
}

TEST(RunMetrics, JsonHasEveryContractKey) {
  RunMetrics m;
  m.scenario = "paper_sim_static";
  m.seed = 7;
  m.outcome = RunOutcome::kSucceeded;
  m.min_clearance_m = std::numeric_limits<double>::infinity();
  TimingStats t;
  t.Add("global_planner", 1.5);
  m.timing_ms = t.Summaries();
  const auto j = nlohmann::json::parse(ToJson(m));
  for (const char* key : {"scenario", "seed", "outcome", "success", "sim_time_s", "goals_reached", "path_length_m",
                          "min_clearance_m", "collisions", "final_xy_error_m", "final_yaw_error_rad", "replans",
                          "recoveries", "wall_time_s", "real_time_factor", "localization", "timing_ms"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["outcome"], "succeeded");
  EXPECT_EQ(j["success"], true);
  EXPECT_TRUE(j["min_clearance_m"].is_null());
  for (const char* key : {"source", "ate_rmse_m", "final_drift_pct"}) EXPECT_TRUE(j["localization"].contains(key));
  for (const char* key : {"mean", "p50", "p99", "max", "count"}) EXPECT_TRUE(j["timing_ms"]["global_planner"].contains(key));
}

TEST(RunMetrics, WritesTheFileAndReportsUnwritablePaths) {
  RunMetrics m;
  m.scenario = "x";
  const std::string path = ::testing::TempDir() + "/metrics_test.json";
  ASSERT_TRUE(WriteMetricsFile(m, path).ok());
  std::ifstream in(path);
  EXPECT_EQ(nlohmann::json::parse(in)["scenario"], "x");
  auto bad = WriteMetricsFile(m, "/nonexistent_dir/m.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("/nonexistent_dir/m.json"), std::string::npos);
}

}  // namespace
}  // namespace bipednav::sim
