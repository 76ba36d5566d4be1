// Runs the built `bipednav` program as a user would (docs/cli.md): exit codes 0 / 2, help,
// version, and the messages of `check` for valid and malformed scenario files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli/run_bipednav.hpp"
#include "tests/scenario/malformed_cases.hpp"

namespace bipednav {
namespace {


TEST(BipednavCli, HelpListsTheSubcommandsAndExitStatus) {
  const Outcome o = RunBipednav("--help");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(Contains(o.out, "check")) << o.out;
  EXPECT_TRUE(Contains(o.out, "--version")) << o.out;
  EXPECT_TRUE(Contains(o.out, "Exit status")) << o.out;
}

TEST(BipednavCli, CheckHelpDescribesEveryOption) {
  const Outcome o = RunBipednav("check --help");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(Contains(o.out, "FILE.yaml")) << o.out;
  EXPECT_TRUE(Contains(o.out, "--quiet")) << o.out;
  EXPECT_TRUE(Contains(o.out, "Print nothing for valid files")) << o.out;
}

TEST(BipednavCli, VersionPrintsTheProgramVersion) {
  const Outcome o = RunBipednav("--version");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out.rfind("bipednav ", 0), 0u) << o.out;
}

TEST(BipednavCli, InfoFromTheBuildTreeNamesTheSourceTreeThroughThePointerFile) {
  const Outcome o = RunBipednav("info");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(Contains(o.out, "data_dir: \"" + std::string(BIPEDNAV_SOURCE_DIR) + "\"\n")) << o.out;
  EXPECT_TRUE(Contains(o.out, "data_dir_found_by: \"pointer file ")) << o.out;
  EXPECT_TRUE(Contains(o.out, "models: \"" + std::string(BIPEDNAV_SOURCE_DIR) + "/models\"\n")) << o.out;
}

TEST(BipednavCli, CheckAcceptsThePaperScenariosAndSummarisesThem) {
  const Outcome o = RunBipednav("check " + Scenario("paper_sim_static.yaml") + " " +
                        Scenario("paper_sim_dynamic.yaml") + " " +
                        Scenario("paper_hw_static.yaml") + " " + Scenario("paper_hw_dynamic.yaml"));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.err, "");
  for (const char* name :
       {"paper_sim_static", "paper_sim_dynamic", "paper_hw_static", "paper_hw_dynamic"}) {
    EXPECT_TRUE(Contains(o.out, std::string(name) + ".yaml: OK")) << name << "\n" << o.out;
  }
  EXPECT_TRUE(Contains(o.out, "obstacles: 9 static, 0 dynamic")) << o.out;
  EXPECT_TRUE(Contains(o.out, "obstacles: 9 static, 1 dynamic")) << o.out;
  EXPECT_TRUE(Contains(o.out, "walls:     [0, 0] .. [10, 8] (10 m x 8 m)")) << o.out;
  EXPECT_TRUE(Contains(o.out, "t = 25 s: [5.5, 0.5, -1.571]")) << o.out;
}

TEST(BipednavCli, QuietCheckPrintsNothingForValidFiles) {
  const Outcome o = RunBipednav("check -q " + Scenario("paper_hw_static.yaml"));
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, "");
}

TEST(BipednavCli, CheckRejectsEveryMalformedFileWithItsKey) {
  for (const test::MalformedCase& c : test::MalformedCases()) {
    const std::string path = test::MalformedDir() + "/" + c.file;
    const Outcome o = RunBipednav("check '" + path + "'");
    EXPECT_EQ(o.exit_code, 2) << c.file;
    EXPECT_TRUE(Contains(o.err, path + ":")) << o.err;
    EXPECT_TRUE(Contains(o.err, c.expected)) << c.expected << "\n" << o.err;
    EXPECT_FALSE(Contains(o.out, "OK")) << o.out;
  }
}

TEST(BipednavCli, OneBadFileAmongGoodOnesFailsTheWholeCheck) {
  const std::string bad = test::MalformedDir() + "/negative_radius.yaml";
  const Outcome o = RunBipednav("check " + Scenario("paper_sim_static.yaml") + " '" + bad + "'");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_TRUE(Contains(o.out, "paper_sim_static.yaml: OK")) << o.out;
  EXPECT_TRUE(Contains(o.err, "world.obstacles[2].radius: must be > 0, got -0.1")) << o.err;
  EXPECT_TRUE(Contains(o.err, "1 of 2")) << o.err;
}

TEST(BipednavCli, MissingFileIsBadInputNamingTheFile) {
  const Outcome o = RunBipednav("check /nonexistent/where.yaml");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_TRUE(Contains(o.err, "/nonexistent/where.yaml")) << o.err;
}

TEST(BipednavCli, UsageErrorsExitWithTwo) {
  const Outcome none = RunBipednav("");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_TRUE(Contains(none.err, "subcommand")) << none.err;

  const Outcome unknown = RunBipednav("frobnicate x.yaml");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(Contains(unknown.err, "unknown subcommand 'frobnicate'")) << unknown.err;

  const Outcome option = RunBipednav("check --bogus " + Scenario("paper_hw_static.yaml"));
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_TRUE(Contains(option.err, "--bogus")) << option.err;

  const Outcome top_option = RunBipednav("--bogus");
  EXPECT_EQ(top_option.exit_code, 2);
  EXPECT_TRUE(Contains(top_option.err, "--bogus")) << top_option.err;

  const Outcome option_only = RunBipednav("check --bogus");
  EXPECT_EQ(option_only.exit_code, 2);
  EXPECT_TRUE(Contains(option_only.err, "--bogus")) << option_only.err;

  const Outcome no_files = RunBipednav("check");
  EXPECT_EQ(no_files.exit_code, 2);
  EXPECT_TRUE(Contains(no_files.err, "FILE.yaml")) << no_files.err;
}

}  // namespace
}  // namespace bipednav
