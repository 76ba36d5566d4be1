// `bipednav run` ended from outside (issue 20): SIGINT or SIGTERM ends the run as failed, with
// the metrics written (atomically) and the video finished; outputs that cannot be written are
// refused before anything is simulated.
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <thread>

#include "tests/cli/child_process.hpp"
#include "tests/cli/run_bipednav.hpp"

namespace bipednav {
namespace {

std::string Temp(const std::string& name) {
  return ::testing::TempDir() + "/robust_" + std::to_string(getpid()) + "_" + name;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

/// Starts `bipednav run` on a long scenario, waits until the run loop is going (the first
/// navigator transition on stderr, from --verbose), sends `signal`, and returns the exit status.
int RunAndSignal(int signal, const std::vector<std::string>& extra, std::string* err) {
  const std::string out_path = Temp("out.txt");
  const std::string err_path = Temp("err.txt");
  std::vector<std::string> argv = {BIPEDNAV_BINARY, "run",
                                   std::string(BIPEDNAV_SOURCE_DIR) + "/scenarios/paper_sim_static.yaml", "--verbose"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  test::ChildProcess child(argv, out_path, err_path);
  EXPECT_TRUE(child.started());
  for (int i = 0; i < 6000 && ReadAll(err_path).find("[t=") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  child.Signal(signal);
  const auto status = child.Wait(120.0);
  *err = ReadAll(err_path);
  return status.value_or(-1000);
}

TEST(RunRobustness, SigtermEndsTheRunAsFailedWithTheMetricsWritten) {
  const std::string metrics = Temp("term.json");
  std::string err;
  EXPECT_EQ(RunAndSignal(SIGTERM, {"--metrics", metrics}, &err), 1) << err;
  const nlohmann::json m = ReadJson(metrics);
  ASSERT_FALSE(m.is_discarded()) << err;
  EXPECT_EQ(m["outcome"], "failed");
  EXPECT_EQ(m["outcome_detail"], "stopped by SIGTERM (stopped on request)");
  EXPECT_EQ(m["scenario"], "paper_sim_static");
  EXPECT_GT(m["sim_time_s"].get<double>(), 0.0);
  EXPECT_LT(m["sim_time_s"].get<double>(), 80.0);
  EXPECT_FALSE(std::filesystem::exists(metrics + ".tmp"));
}

TEST(RunRobustness, SigintEndsTheRunAsFailedAndFinishesTheVideo) {
  const std::string metrics = Temp("int.json");
  const std::string video = Temp("int.mp4");
  std::string err;
  EXPECT_EQ(RunAndSignal(SIGINT, {"--metrics", metrics, "--video", video, "--video-size", "64x48"}, &err), 1) << err;
  const nlohmann::json m = ReadJson(metrics);
  ASSERT_FALSE(m.is_discarded()) << err;
  EXPECT_EQ(m["outcome"], "failed");
  EXPECT_EQ(m["outcome_detail"], "stopped by SIGINT (stopped on request)");
  EXPECT_GT(std::filesystem::file_size(video), 0u);
  EXPECT_TRUE(Contains(err, "bipednav run: failed: stopped by SIGINT")) << err;
}

TEST(RunRobustness, UnwritableOutputsAreRefusedBeforeTheRun) {
  const std::string scenario = Scenario("paper_sim_static.yaml");
  const Outcome metrics = RunBipednav("run " + scenario + " --metrics /nonexistent/dir/m.json");
  EXPECT_EQ(metrics.exit_code, 2);
  EXPECT_TRUE(Contains(metrics.err, "--metrics /nonexistent/dir/m.json: cannot create it: the directory /nonexistent/dir does not exist"))
      << metrics.err;
  EXPECT_EQ(metrics.out, "");  // nothing was simulated: no summary line
  const Outcome video = RunBipednav("run " + scenario + " --video /nonexistent/v.mp4");
  EXPECT_EQ(video.exit_code, 2);
  EXPECT_TRUE(Contains(video.err, "--video /nonexistent/v.mp4")) << video.err;
  const Outcome figure = RunBipednav("run " + scenario + " --figure '" + ::testing::TempDir() + "' --figure-times 1");
  EXPECT_EQ(figure.exit_code, 2);
  EXPECT_TRUE(Contains(figure.err, "cannot create it: it is a directory")) << figure.err;
  const Outcome device = RunBipednav("run " + scenario + " --metrics /dev/null");
  EXPECT_EQ(device.exit_code, 2);
  EXPECT_TRUE(Contains(device.err, "cannot create it: it exists and is not a regular file")) << device.err;
}

}  // namespace
}  // namespace bipednav
