// `bipednav run --card F.png` end to end (issue 19): the card is a PNG of the documented size;
// drawing it changes no metric (identical with and without it); a bad path or a Python without
// matplotlib is bad input (exit 2) before the run starts; a card is written atomically, so no
// temp files stay behind and a failed card leaves an older file untouched.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "sim/render/png_io.hpp"
#include "tests/cli/comparable_metrics.hpp"
#include "tests/cli/run_bipednav.hpp"

namespace bipednav {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / (name + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir.string();
}

TEST(RunCard, DrawsTheCardAndChangesNoMetric) {
  const std::string dir = TempDir("card");
  const std::string card = dir + "/card.png", with = dir + "/with.json", without = dir + "/without.json";
  const Outcome a = RunBipednav("run " + Scenario("paper_hw_static.yaml") + " --no-progress --metrics " +
                                ShellQuote(with) + " --card " + ShellQuote(card));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Outcome b = RunBipednav("run " + Scenario("paper_hw_static.yaml") + " --no-progress --metrics " + ShellQuote(without));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const nlohmann::json mw = ComparableMetrics(with), mo = ComparableMetrics(without);
  ASSERT_FALSE(mw.is_discarded());
  EXPECT_EQ(mw, mo) << "metrics differ with and without --card";
  auto image = sim::render::ReadPng(card);
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image->width, 1700);  // 17 x 9.5 in at 100 dpi (tools/card/run_card.py)
  EXPECT_EQ(image->height, 950);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 3) << "temp files left next to the card";
  fs::remove_all(dir);
}

TEST(RunCard, BadPathOrNoMatplotlibIsBadInputBeforeTheRun) {
  const std::string dir = TempDir("card_bad");
  const std::string metrics = dir + "/m.json";
  const Outcome bad = RunBipednav("run " + Scenario("paper_hw_static.yaml") + " --no-progress --metrics " +
                                  ShellQuote(metrics) + " --card /nonexistent_bipednav_dir/c.png");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, "--card /nonexistent_bipednav_dir/c.png: cannot create it: the directory "
                                "/nonexistent_bipednav_dir does not exist")) << bad.err;
  EXPECT_FALSE(fs::exists(metrics)) << "the run started";
  const std::string card = dir + "/c.png";
  std::ofstream(card) << "older card";
  const Outcome no_plot = RunShell("BIPEDNAV_PYTHON=/bin/false '" + std::string(BIPEDNAV_BINARY) + "' run " +
                                   Scenario("paper_hw_static.yaml") + " --no-progress --card " + ShellQuote(card));
  EXPECT_EQ(no_plot.exit_code, 2);
  EXPECT_TRUE(Contains(no_plot.err, "matplotlib")) << no_plot.err;
  EXPECT_EQ(ReadAll(card), "older card");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bipednav
