// The process pool against real children (/bin/sh): exit statuses, deaths by signal, time
// limits, a program that cannot start, and never more children at once than asked.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>

#include "tests/sweep/sweep_test_util.hpp"
#include "tools/sweep/process_pool.hpp"

namespace bipednav::sweep {
namespace {

ChildSpec Shell(const std::string& script, const std::filesystem::path& log, double limit = 0.0) {
  return ChildSpec{{"sh", "-c", script}, log.string(), limit};
}

TEST(ProcessPool, ExitStatusesSignalsAndLogs) {
  const auto dir = FreshDir();
  std::vector<ChildSpec> specs{Shell("echo out; echo err >&2; exit 0", dir / "0.log"), Shell("exit 3", dir / "1.log"),
                               Shell("kill -SEGV $$", dir / "2.log"), Shell("read x; echo \"[$x]\"", dir / "3.log")};
  std::map<std::size_t, ChildResult> results;
  const bool completed = RunPool(PoolOptions{"/bin/sh", 2}, specs, [&](const ChildResult& r) { results[r.index] = r; },
                                 [](int) {});
  EXPECT_TRUE(completed);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[0].exit_code, 0);
  EXPECT_EQ(results[1].exit_code, 3);
  EXPECT_EQ(results[2].signal, SIGSEGV);
  EXPECT_EQ(results[2].exit_code, 128 + SIGSEGV);
  EXPECT_EQ(SignalName(results[2].signal), "SIGSEGV");
  std::ifstream log(dir / "0.log");
  std::string a, b;
  std::getline(log, a);
  std::getline(log, b);
  EXPECT_EQ(a + b, "outerr");  // stdout and stderr in one log
  std::ifstream stdin_log(dir / "3.log");
  std::getline(stdin_log, a);
  EXPECT_EQ(a, "[]");  // stdin is /dev/null
}

TEST(ProcessPool, TimeLimitKillsAndAMissingProgramIsReported) {
  const auto dir = FreshDir();
  std::map<std::size_t, ChildResult> results;
  RunPool(PoolOptions{"/bin/sh", 2}, {Shell("sleep 30", dir / "0.log", 0.5)},
          [&](const ChildResult& r) { results[r.index] = r; }, [](int) {});
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].timed_out);
  EXPECT_EQ(results[0].signal, SIGTERM);
  results.clear();
  RunPool(PoolOptions{(dir / "no-such-program").string(), 1}, {Shell("true", dir / "1.log")},
          [&](const ChildResult& r) { results[r.index] = r; }, [](int) {});
  ASSERT_EQ(results.size(), 1u);
  EXPECT_NE(results[0].spawn_error.find("no-such-program"), std::string::npos);
}

TEST(ProcessPool, NeverMoreThanJobsAtOnce) {
  const auto dir = FreshDir();
  std::filesystem::create_directories(dir / "running");
  // Each child marks itself running, counts the marks, waits a little and unmarks.
  const std::string script = "touch " + (dir / "running").string() + "/$$; ls " + (dir / "running").string() +
                             " | wc -l >> " + (dir / "counts").string() + "; sleep 0.2; rm " +
                             (dir / "running").string() + "/$$";
  std::vector<ChildSpec> specs;
  for (int i = 0; i < 9; ++i) specs.push_back(Shell(script, dir / (std::to_string(i) + ".log")));
  int most_running = 0, finished = 0;
  RunPool(PoolOptions{"/bin/sh", 3}, specs, [&](const ChildResult& r) { finished += r.exit_code == 0 ? 1 : 0; },
          [&](int running) { most_running = std::max(most_running, running); });
  EXPECT_EQ(finished, 9);
  EXPECT_LE(most_running, 3);
  std::ifstream counts(dir / "counts");
  int n = 0, lines = 0;
  while (counts >> n) {
    ++lines;
    EXPECT_LE(n, 3);
  }
  EXPECT_EQ(lines, 9);
}

}  // namespace
}  // namespace bipednav::sweep
