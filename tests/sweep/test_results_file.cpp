// Results files: lines appended by concurrent processes stay whole, a torn line is set apart and
// skipped by readers, shards are merged and repeated runs counted once.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "tests/sweep/sweep_test_util.hpp"
#include "tools/os/atomic_file.hpp"
#include "tools/sweep/results_file.hpp"
#include "tools/sweep/run_plan.hpp"

namespace bipednav::sweep {
namespace {

std::string Line(const std::string& file, int seed, const std::string& padding = "") {
  nlohmann::json j{{"scenario", "s"}, {"scenario_file", file}, {"seed", seed}, {"parameters_hash", "h"}, {"pad", padding}};
  return j.dump();
}

TEST(ResultsFile, ConcurrentAppendsNeverInterleave) {
  const auto dir = FreshDir();
  const std::string path = (dir / "results.jsonl").string();
  const int writers = 6, lines = 150;
  std::vector<pid_t> children;
  for (int w = 0; w < writers; ++w) {
    const pid_t pid = fork();
    if (pid == 0) {
      // Long lines (16 KiB), far beyond what a single pipe write guarantees.
      for (int i = 0; i < lines; ++i) {
        if (!os::AppendLine(path, Line("w" + std::to_string(w), i, std::string(16384, 'a' + w)))) _exit(1);
      }
      _exit(0);
    }
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  const ResultLines read = ReadResults(dir);
  EXPECT_TRUE(read.warnings.empty());
  EXPECT_EQ(read.runs.size(), static_cast<std::size_t>(writers * lines));
}

TEST(ResultsFile, ATornLineIsSetApartAndSkipped) {
  const auto dir = FreshDir();
  const std::string path = (dir / "results.jsonl").string();
  ASSERT_TRUE(os::AppendLine(path, Line("a", 1)));
  std::ofstream(path, std::ios::app) << Line("b", 2).substr(0, 30);  // a writer killed mid-line
  ASSERT_TRUE(os::AppendLine(path, Line("c", 3)));
  const ResultLines read = ReadResults(dir);
  ASSERT_EQ(read.runs.size(), 2u);
  EXPECT_EQ(read.runs[1]["scenario_file"], "c");
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("results.jsonl:2:"), std::string::npos) << read.warnings[0];
}

TEST(ResultsFile, ShardsMergeAndRepeatsCountOnce) {
  const auto dir = FreshDir();
  EXPECT_EQ(ResultsPath(dir, 0, 0), dir / "results.jsonl");
  EXPECT_EQ(ResultsPath(dir, 2, 3), dir / "shards" / "results-2-of-3.jsonl");
  ASSERT_TRUE(os::AppendLine(ResultsPath(dir, 1, 2).string(), Line("a", 1)));
  ASSERT_TRUE(os::AppendLine(ResultsPath(dir, 2, 2).string(), Line("a", 2)));
  ASSERT_TRUE(os::AppendLine(ResultsPath(dir, 0, 0).string(), Line("a", 2)));  // the same run again
  WriteText(dir / "shards" / "notes.txt", "not results");
  const ResultLines read = ReadResults(dir);
  EXPECT_EQ(read.files.size(), 3u);
  EXPECT_EQ(read.runs.size(), 2u);
  EXPECT_EQ(RunKeyOf(read.runs[0]), RunKey("a", 2, "h"));  // results.jsonl is read first
  EXPECT_EQ(RunKeyOf(nlohmann::json{{"seed", 1}}), "");
}

TEST(AtomicFile, ReplacesWholeAndNamesUnwritablePaths) {
  const auto dir = FreshDir();
  const std::string path = (dir / "a" / "b.txt").string();
  ASSERT_TRUE(os::WriteFileAtomically(path, "first"));
  ASSERT_TRUE(os::WriteFileAtomically(path, "second"));
  EXPECT_EQ(*os::ReadFile(path), "second");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp." + std::to_string(getpid())));
  WriteText(dir / "file", "x");
  auto bad = os::WriteFileAtomically((dir / "file" / "inside.txt").string(), "x");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("inside.txt"), std::string::npos) << bad.error();
}

}  // namespace
}  // namespace bipednav::sweep
