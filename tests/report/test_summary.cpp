// The summary of hand-made results lines against counts done by hand: outcomes, Wilson rates
// per group, the BARN-style score's clip, the worst runs' order, pairing for --against, and the
// same summary whatever order the lines come in.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tools/report/summary.hpp"
#include "tools/report/summary_json.hpp"

namespace bipednav::report {
namespace {

nlohmann::json Line(const std::string& scenario, const std::string& family, double difficulty, int seed,
                    const std::string& outcome, double t, double clearance, double t_opt = 10.0, double vel = 0.5) {
  nlohmann::json metrics{{"outcome", outcome}, {"success", outcome == "succeeded"}, {"sim_time_s", t},
                         {"path_length_m", t * 0.4}, {"min_clearance_m", clearance}, {"outcome_detail", outcome}};
  return {{"scenario", scenario},
          {"scenario_file", "scenarios/" + family + "/" + scenario + ".yaml"},
          {"family", family},
          {"difficulty", difficulty},
          {"seed", seed},
          {"parameters", {{"nav.max_vel_x", vel}}},
          {"parameters_hash", vel == 0.5 ? "p05" : "p04"},
          {"revision", "abc"},
          {"exit_code", outcome == "succeeded" ? 0 : 1},
          {"metrics", metrics},
          {"optimal_path_length_m", t_opt * vel},
          {"optimal_time_s", t_opt}};
}

std::vector<nlohmann::json> Lines() {
  return {Line("f1", "forest", 0.2, 1, "succeeded", 15.0, 0.3),   // 15 s < 2 t_opt: score 0.5
          Line("f2", "forest", 0.2, 1, "succeeded", 40.0, 0.2),   // 40 s = 4 t_opt: 0.25
          Line("f3", "forest", 0.8, 1, "collision", 12.0, 0.0),
          Line("f4", "forest", 0.8, 1, "succeeded", 100.0, 0.1),  // beyond 8 t_opt: 1/8
          Line("r1", "rooms", 0.5, 1, "timeout", 60.0, 0.25),
          Line("r2", "rooms", 0.5, 1, "succeeded", 25.0, 0.4)};
}

TEST(Summary, CountsRatesAndScoresByHand) {
  std::vector<nlohmann::json> lines = Lines();
  nlohmann::json crashed = Line("r3", "rooms", 0.5, 1, "succeeded", 1.0, 1.0);
  crashed["metrics"] = nullptr;
  crashed["error"] = "ended by SIGKILL";
  lines.push_back(crashed);
  const std::vector<RunRow> rows = ToRows(lines);
  const Summary s = Summarize(rows, {{"name", "t"}, {"runs_planned", 8}});
  EXPECT_EQ(s.all.runs, 7);
  EXPECT_EQ(s.all.succeeded, 4);
  EXPECT_EQ(s.all.collisions, 1);
  EXPECT_EQ(s.all.timeouts, 1);
  EXPECT_EQ(s.all.crashed, 1);
  EXPECT_EQ(*s.runs_planned, 8);
  const Proportion expected = Wilson(4, 7);
  EXPECT_DOUBLE_EQ(s.all.success.lower, expected.lower);
  // Scores: 0.5, 0.25, 0 (collision), 0.125, 0 (timeout), 0.4 (25 s = 2.5 t_opt), 0 (crashed).
  EXPECT_NEAR(s.all.score_mean, (0.5 + 0.25 + 0.125 + 0.4) / 7.0, 1e-12);
  ASSERT_EQ(s.families.size(), 2u);
  EXPECT_EQ(s.families[0].label, "forest");
  EXPECT_EQ(s.families[0].runs, 4);
  EXPECT_EQ(s.families[0].success.successes, 3);
  EXPECT_EQ(s.families[1].timeouts, 1);
  ASSERT_EQ(s.family_difficulties.size(), 3u);
  EXPECT_EQ(s.family_difficulties[1].label, "forest 0.8");
  EXPECT_EQ(s.family_difficulties[1].collisions, 1);
  EXPECT_EQ(s.difficulties[0].label, "0.2");
  EXPECT_EQ(s.families[0].sim_time_s.n, 3);               // succeeded runs only
  EXPECT_DOUBLE_EQ(s.families[0].sim_time_s.median, 40.0);
  EXPECT_DOUBLE_EQ(s.families[0].time_over_optimal.max, 10.0);
  EXPECT_EQ(s.families[0].min_clearance_m.n, 4);          // every run with metrics
  // Worst first: the crash, the collision, the timeout, then the lowest scores.
  ASSERT_GE(s.worst.size(), 4u);
  EXPECT_EQ(s.worst[0].scenario, "r3");
  EXPECT_EQ(s.worst[1].scenario, "f3");
  EXPECT_EQ(s.worst[2].scenario, "r1");
  EXPECT_EQ(s.worst[3].scenario, "f4");
  EXPECT_EQ(s.worst[0].detail, "ended by SIGKILL");
}

TEST(Summary, BarnScoreClip) {
  EXPECT_DOUBLE_EQ(*BarnScore(true, 5.0, 10.0), 0.5);
  EXPECT_DOUBLE_EQ(*BarnScore(true, 30.0, 10.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(*BarnScore(true, 500.0, 10.0), 0.125);
  EXPECT_DOUBLE_EQ(*BarnScore(false, 5.0, 10.0), 0.0);
  EXPECT_FALSE(BarnScore(true, 5.0, std::nullopt));
}

TEST(Summary, SameRunsSameSummaryInAnyOrder) {
  std::vector<nlohmann::json> lines = Lines();
  const std::string reference = SummaryJson(Summarize(ToRows(lines), nullptr)).dump();
  std::mt19937 rng(4);
  for (int k = 0; k < 5; ++k) {
    std::shuffle(lines.begin(), lines.end(), rng);
    EXPECT_EQ(SummaryJson(Summarize(ToRows(lines), nullptr)).dump(), reference);
  }
  const nlohmann::ordered_json j = SummaryJson(Summarize(ToRows(lines), nullptr));
  for (const char* key : {"runs", "succeeded", "collisions", "timeouts", "success_rate", "families", "difficulties",
                          "parameter_sets", "worst_runs"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["families"]["forest"]["success_rate"].contains("lower"));
  EXPECT_EQ(j["worst_runs"][0]["command"], "bipednav run scenarios/forest/f3.yaml --seed 1 --set nav.max_vel_x=0.5");
}

TEST(Compare, PairsByScenarioSeedAndParameterSet) {
  std::vector<nlohmann::json> there_lines = Lines();
  std::vector<nlohmann::json> here_lines = Lines();
  here_lines[2] = Line("f3", "forest", 0.8, 1, "succeeded", 20.0, 0.2);  // fixed here
  here_lines[4] = Line("r1", "rooms", 0.5, 1, "succeeded", 30.0, 0.2);   // fixed here
  here_lines[0] = Line("f1", "forest", 0.2, 1, "timeout", 60.0, 0.2);    // broken here
  here_lines.push_back(Line("extra", "rooms", 0.5, 1, "succeeded", 20.0, 0.3));
  auto c = Compare(ToRows(here_lines), ToRows(there_lines), "old");
  ASSERT_TRUE(c) << c.error();
  EXPECT_EQ(c->paired_by, "scenario, seed and parameter set");
  EXPECT_EQ(c->all.pairs, 6);
  EXPECT_EQ(c->unpaired_here, 1);
  EXPECT_EQ(c->all.here_only, 2);
  EXPECT_EQ(c->all.there_only, 1);
  EXPECT_DOUBLE_EQ(c->all.mcnemar_p, McNemarExactP(2, 1));
  EXPECT_NEAR(c->all.difference, 5.0 / 6.0 - 4.0 / 6.0, 1e-12);
  ASSERT_EQ(c->families.size(), 2u);
  EXPECT_EQ(c->families[1].label, "rooms");
  EXPECT_EQ(c->families[1].here_only, 1);
  // Different single parameter sets pair by scenario and seed; several without a shared one fail.
  for (nlohmann::json& l : there_lines) l["parameters_hash"] = "other";
  auto loose = Compare(ToRows(here_lines), ToRows(there_lines), "old");
  ASSERT_TRUE(loose) << loose.error();
  EXPECT_EQ(loose->paired_by, "scenario and seed");
  here_lines.push_back(Line("f1", "forest", 0.2, 1, "succeeded", 15.0, 0.3, 10.0, 0.4));
  EXPECT_FALSE(Compare(ToRows(here_lines), ToRows(there_lines), "old"));
}

}  // namespace
}  // namespace bipednav::report
