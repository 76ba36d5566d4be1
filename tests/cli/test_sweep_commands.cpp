// `bipednav generate`, `sweep` and `report` as a user runs them: same arguments same files, bad
// input exit 2 naming the problem, a tiny sweep run, resumed, sharded, timed out and interrupted,
// and its report read back: summary.json's keys, index.html's embedded PNGs decoded by Pillow
// (python3-pil, a reader nobody here wrote), the merged shards' summary equal to the whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_bipednav.hpp"

namespace bipednav {
namespace {

namespace fs = std::filesystem;

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("bipednav_sweep_cli_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Q(const fs::path& p) { return ShellQuote(p.string()); }

/// Two worlds of the smallest rooms (a ~3 m walk each), one seed: a sweep of two short runs.
fs::path TinyManifest(const fs::path& dir, const std::string& extra = "") {
  std::ofstream(dir / "tiny.yaml") << "name: tiny\nscenarios:\n  - {generate: rooms, count: 2, seed: 1, difficulty: 0}\n"
                                      "seeds: [1]\nparameters:\n  nav.max_vel_x: [0.5]\n" << extra;
  return dir / "tiny.yaml";
}

std::vector<nlohmann::json> ResultLines(const fs::path& file) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

TEST(Generate, SameArgumentsSameBytesAndEveryFileChecks) {
  const fs::path dir = Fresh("generate");
  for (const char* sub : {"a", "b"}) {
    const Outcome o = RunBipednav("generate pedestrians --count 3 --seed 4 --difficulty 0.7 --out " + Q(dir / sub));
    ASSERT_EQ(o.exit_code, 0) << o.err;
    EXPECT_TRUE(Contains(o.out, "pedestrians_d070_s4_002.yaml: route ")) << o.out;
  }
  ASSERT_EQ(RunBipednav("generate pedestrians --count 2 --seed 4 --difficulty 0.7 --out " + Q(dir / "c")).exit_code, 0);
  for (const char* name : {"pedestrians_d070_s4_000.yaml", "pedestrians_d070_s4_001.yaml"}) {
    EXPECT_EQ(ReadAll((dir / "a" / name).string()), ReadAll((dir / "b" / name).string()));
    EXPECT_EQ(ReadAll((dir / "a" / name).string()), ReadAll((dir / "c" / name).string()));  // world i ignores --count
  }
  const Outcome check = RunBipednav("check " + Q(dir / "a") + "/*.yaml");
  EXPECT_EQ(check.exit_code, 0) << check.err;
}

TEST(Generate, BadArgumentsExit2NamingThem) {
  const fs::path dir = Fresh("generate_bad");
  const Outcome kind = RunBipednav("generate jungle --out " + Q(dir));
  EXPECT_EQ(kind.exit_code, 2);
  EXPECT_TRUE(Contains(kind.err, "unknown scenario family 'jungle' (families: forest, rooms, pedestrians, open)")) << kind.err;
  const Outcome difficulty = RunBipednav("generate forest --difficulty 1.5 --out " + Q(dir));
  EXPECT_EQ(difficulty.exit_code, 2);
  EXPECT_TRUE(Contains(difficulty.err, "--difficulty: the difficulty must be in [0, 1]")) << difficulty.err;
  EXPECT_EQ(RunBipednav("generate forest").exit_code, 2);  // --out is required
}

TEST(Sweep, BadManifestAndOptionsExit2) {
  const fs::path dir = Fresh("sweep_bad");
  std::ofstream(dir / "bad.yaml") << "name: bad\nscenarios:\n  - {generate: rooms, count: 1}\nseeds: [1]\n"
                                     "parameters:\n  nav.max_vel_x: [fast]\n";
  const Outcome bad = RunBipednav("sweep " + Q(dir / "bad.yaml") + " --out " + Q(dir / "out"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, (dir / "bad.yaml").string() + ":6: parameters.nav.max_vel_x[0]: expected a number, "
                                                              "got 'fast'")) << bad.err;
  // In range for the parameter table, refused when the run is built (the depth median needs an
  // odd window): found before anything runs, as `bipednav run` would refuse it.
  std::ofstream(dir / "even.yaml") << "name: even\nscenarios:\n  - {generate: rooms, count: 1}\n"
                                      "parameters:\n  nav.depth_median_window: [3, 4]\n";
  const Outcome even = RunBipednav("sweep " + Q(dir / "even.yaml") + " --out " + Q(dir / "out"));
  EXPECT_EQ(even.exit_code, 2);
  EXPECT_TRUE(Contains(even.err, "rooms_d050_s0_000.yaml: ") && Contains(even.err, "(with parameters "
                                                                                     "{\"nav.depth_median_window\":4})"))
      << even.err;
  EXPECT_FALSE(Contains(even.err, "\"nav.depth_median_window\":3")) << even.err;
  const fs::path tiny = TinyManifest(dir);
  const Outcome partition = RunBipednav("sweep " + Q(tiny) + " --out " + Q(dir / "out") + " --partition short");
  EXPECT_EQ(partition.exit_code, 2);
  EXPECT_TRUE(Contains(partition.err, "--partition needs --slurm")) << partition.err;
  const Outcome shard = RunBipednav("sweep " + Q(tiny) + " --out " + Q(dir / "out") + " --shard 3/2");
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_TRUE(Contains(shard.err, "--shard: needs 1 <= I <= N")) << shard.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "results.jsonl"));
}

TEST(Sweep, RunsResumesShardsAndReports) {
  const fs::path dir = Fresh("sweep_run");
  const fs::path tiny = TinyManifest(dir);
  const Outcome first = RunBipednav("sweep " + Q(tiny) + " --out " + Q(dir / "whole") + " --jobs 2");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto lines = ResultLines(dir / "whole" / "results.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  for (const nlohmann::json& l : lines) {
    for (const char* key : {"scenario", "scenario_file", "seed", "parameters", "parameters_hash", "revision",
                            "exit_code", "metrics", "optimal_path_length_m", "optimal_time_s"}) {
      EXPECT_TRUE(l.contains(key)) << key << " in " << l.dump();
    }
    EXPECT_EQ(l["parameters"], nlohmann::json({{"nav.max_vel_x", 0.5}}));
    EXPECT_EQ(l["metrics"]["seed"], 1);
    EXPECT_EQ(l["exit_code"], l["metrics"]["success"].get<bool>() ? 0 : 1);
    EXPECT_TRUE(fs::exists(dir / "whole" / l["scenario_file"].get<std::string>()));
  }
  const Outcome again = RunBipednav("sweep " + Q(tiny) + " --out " + Q(dir / "whole"));
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_TRUE(Contains(again.err, "2 of 2 runs already recorded; skipped")) << again.err;
  EXPECT_EQ(ResultLines(dir / "whole" / "results.jsonl").size(), 2u);
  for (const char* shard : {"1/2", "2/2"}) {
    const Outcome o = RunBipednav("sweep " + Q(tiny) + " --out " + Q(dir / "sharded") + " --shard " + shard);
    ASSERT_EQ(o.exit_code, 0) << o.err;
  }
  EXPECT_EQ(ResultLines(dir / "sharded" / "shards" / "results-2-of-2.jsonl").size(), 1u);

  const Outcome whole = RunBipednav("report " + Q(dir / "whole") + " --out " + Q(dir / "report_whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const Outcome merged = RunBipednav("report " + Q(dir / "sharded") + " --out " + Q(dir / "report_sharded") + " --no-plots");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(ReadAll((dir / "report_whole" / "summary.json").string()), ReadAll((dir / "report_sharded" / "summary.json").string()));
  const nlohmann::json summary = nlohmann::json::parse(ReadAll((dir / "report_whole" / "summary.json").string()));
  EXPECT_EQ(summary["runs"], 2);
  EXPECT_EQ(summary["runs_planned"], 2);
  EXPECT_EQ(summary["succeeded"].get<int>() + summary["collisions"].get<int>() + summary["timeouts"].get<int>() +
                summary["failed"].get<int>() + summary["crashed"].get<int>(), 2);
  EXPECT_TRUE(summary["families"]["rooms"]["success_rate"].contains("upper"));
  EXPECT_EQ(summary["parameter_sets"].size(), 1u);
  EXPECT_TRUE(Contains(ReadAll((dir / "report_whole" / "summary.md").string()), "## Worst runs"));
  // Every embedded image is a PNG Pillow can decode; the page fetches nothing.
  const std::string html = (dir / "report_whole" / "index.html").string();
  const Outcome pngs = RunShell("/usr/bin/python3 -c \"import base64, io, re, sys; from PIL import Image; "
                                "h = open(sys.argv[1]).read(); found = re.findall('data:image/png;base64,([A-Za-z0-9+/=]+)', h); "
                                "sizes = [Image.open(io.BytesIO(base64.b64decode(i))).size for i in found]; "
                                "assert 'http' not in h; print(len(found), min(w for w, _ in sizes))\" " + ShellQuote(html));
  ASSERT_EQ(pngs.exit_code, 0) << pngs.err;
  EXPECT_EQ(pngs.out.substr(0, 2), "5 ") << pngs.out;  // rates, difficulty, distributions, two worlds
}

TEST(Sweep, ARunOverItsTimeLimitIsStoppedAndRecorded) {
  const fs::path dir = Fresh("sweep_timeout");
  const fs::path tiny = TinyManifest(dir);
  const Outcome o = RunBipednav("sweep " + Q(tiny) + " --out " + Q(dir / "out") + " --run-timeout 0.5 --jobs 2");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto lines = ResultLines(dir / "out" / "results.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  int stopped = 0;
  for (const nlohmann::json& l : lines) {
    EXPECT_TRUE(Contains(l["error"].get<std::string>(), "time limit")) << l.dump();
    if (l["metrics"].is_object()) {
      // The run caught the sweep's SIGTERM and ended as failed with its metrics written.
      EXPECT_EQ(l["exit_code"], 1) << l.dump();
      EXPECT_EQ(l["metrics"]["outcome"], "failed") << l.dump();
      EXPECT_TRUE(Contains(l["metrics"]["outcome_detail"].get<std::string>(), "SIGTERM")) << l.dump();
      ++stopped;
    } else {
      // SIGTERM came before the run set up its handlers (a heavily loaded machine).
      EXPECT_EQ(l["signal"], "SIGTERM") << l.dump();
    }
  }
  const Outcome r = RunBipednav("report " + Q(dir / "out") + " --out " + Q(dir / "report") + " --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(ReadAll((dir / "report" / "summary.json").string()));
  EXPECT_EQ(summary["failed"], stopped);
  EXPECT_EQ(summary["crashed"], 2 - stopped);
  EXPECT_EQ(summary["succeeded"], 0);
}

TEST(Sweep, AnInterruptedSweepKeepsWhatItRecordedAndResumes) {
  const fs::path dir = Fresh("sweep_interrupt");
  // Walking slowly, each run lasts seconds of wall time, so the interrupt sent 0.1 s after the
  // first result line always finds the second run going (at 0.5 m/s a fast machine finished
  // both runs before the signal came).
  std::ofstream(dir / "slow.yaml") << "name: slow\nscenarios:\n  - {generate: rooms, count: 2, seed: 1, difficulty: 0}\n"
                                      "seeds: [1]\nparameters:\n  nav.max_vel_x: [0.15]\n";
  const fs::path tiny = dir / "slow.yaml";
  const std::string results = (dir / "out" / "results.jsonl").string();
  const Outcome o = RunShell("'" + std::string(BIPEDNAV_BINARY) + "' sweep " + Q(tiny) + " --out " + Q(dir / "out") +
                             " --jobs 1 & p=$!; while [ \"$(cat " + ShellQuote(results) +
                             " 2>/dev/null | wc -l)\" -lt 1 ]; do sleep 0.1; done; kill -INT $p; wait $p; echo \"rc=$?\"");
  EXPECT_TRUE(Contains(o.out, "rc=1")) << o.out << o.err;
  EXPECT_TRUE(Contains(o.err, "interrupted; run the same command again")) << o.err;
  EXPECT_EQ(ResultLines(results).size(), 1u);
  const Outcome resumed = RunBipednav("sweep " + Q(tiny) + " --out " + Q(dir / "out"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(ResultLines(results).size(), 2u);
}

}  // namespace
}  // namespace bipednav
