// `bipednav run --video/--figure` end to end (issue 8): the MP4 decodes with the asked size and
// one frame per 1/fps of sim time; rendering does not change the navigation (metrics identical
// with and without video); a run that fails early still leaves a playable video; the figure strip
// is a PNG with one panel per requested time.
#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/render/png_io.hpp"
#include "sim/render/video_probe.hpp"
#include "tests/cli/comparable_metrics.hpp"
#include "tests/cli/run_bipednav.hpp"

namespace bipednav {
namespace {

std::string Temp(const std::string& name) { return ::testing::TempDir() + "/" + name + "_" + std::to_string(getpid()); }

TEST(RunVideo, DecodesWithTheRightSizeAndFrameCountAndChangesNothing) {
  const std::string scenario = Scenario("paper_hw_static.yaml");
  const std::string video = Temp("video") + ".mp4", with = Temp("with") + ".json", without = Temp("without") + ".json";
  const Outcome a = RunBipednav("run " + scenario + " --metrics '" + with + "' --video '" + video +
                                "' --video-size 320x240 --video-fps 10");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Outcome b = RunBipednav("run " + scenario + " --metrics '" + without + "'");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const nlohmann::json mw = ComparableMetrics(with), mo = ComparableMetrics(without);
  ASSERT_FALSE(mw.is_discarded());
  EXPECT_EQ(mw, mo) << "metrics differ with and without --video";
  auto info = sim::render::ProbeVideo(video);
  ASSERT_TRUE(info.ok()) << info.error();
  EXPECT_EQ(info->width, 320);
  EXPECT_EQ(info->height, 240);
  const double expected = mw["sim_time_s"].get<double>() * 10.0;
  EXPECT_NEAR(info->frames, expected, 2.0);
}

TEST(RunVideo, ARunThatFailsEarlyLeavesAPlayableVideoAndItsMetrics) {
  const std::string path = Temp("short") + ".yaml";
  std::ofstream(path) << R"(
name: too_short
duration: 3
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [8, 0, 0]}]
)";
  const std::string video = Temp("short") + ".mp4", metrics = Temp("short") + ".json";
  const Outcome o = RunBipednav("run '" + path + "' --metrics '" + metrics + "' --video '" + video +
                                "' --video-size 320x240 --video-fps 10");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(ComparableMetrics(metrics)["outcome"], "timeout");
  auto info = sim::render::ProbeVideo(video);
  ASSERT_TRUE(info.ok()) << info.error();
  EXPECT_NEAR(info->frames, 30, 2);
}

TEST(RunFigure, WritesOnePanelPerRequestedTime) {
  const std::string png = Temp("figure") + ".png";
  const Outcome o = RunBipednav("run " + Scenario("paper_hw_static.yaml") + " --figure '" + png + "' --figure-times 0,5,10");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  auto image = sim::render::ReadPng(png);
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_GT(image->width, 2 * image->height);  // three panels side by side
  EXPECT_EQ(RunBipednav("run " + Scenario("paper_hw_static.yaml") + " --figure '" + png + "'").exit_code, 2);
}

}  // namespace
}  // namespace bipednav
