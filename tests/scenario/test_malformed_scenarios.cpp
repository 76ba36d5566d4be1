// Every malformed scenario file is rejected, and the message names the file, the line, the key
// path and what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "sim/scenario/scenario_loader.hpp"
#include "tests/scenario/malformed_cases.hpp"

namespace bipednav::sim {
namespace {

using test::MalformedCase;
using test::MalformedCases;
using test::MalformedDir;

class MalformedScenario : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedScenario, IsRejectedNamingFileLineAndKey) {
  const MalformedCase& c = GetParam();
  const std::string path = MalformedDir() + "/" + c.file;
  const Result<Scenario> r = LoadScenario(path);
  ASSERT_FALSE(r.ok()) << path << " was accepted";
  const std::string prefix = path + (c.line > 0 ? ":" + std::to_string(c.line) : "") + ": ";
  EXPECT_NE(r.error().find(prefix + c.expected), std::string::npos)
      << "expected '" << prefix << c.expected << "' in:\n"
      << r.error();
}

INSTANTIATE_TEST_SUITE_P(Files, MalformedScenario, ::testing::ValuesIn(MalformedCases()),
                         [](const ::testing::TestParamInfo<MalformedCase>& param_info) {
                           return std::filesystem::path(param_info.param.file).stem().string();
                         });

TEST(MalformedScenarioTable, CoversEveryFileInTheFolder) {
  std::set<std::string> listed;
  for (const MalformedCase& c : MalformedCases()) listed.insert(c.file);
  std::set<std::string> on_disk;
  for (const auto& entry : std::filesystem::directory_iterator(MalformedDir())) {
    if (entry.path().extension() == ".yaml") on_disk.insert(entry.path().filename().string());
  }
  EXPECT_EQ(listed, on_disk);
  EXPECT_GE(on_disk.size(), 15u);
}

TEST(MalformedScenarioTable, ReportsEveryProblemNotJustTheFirst) {
  const std::string text =
      "name: Bad Name\n"                                              // 1
      "duration: -5\n"                                                // 2
      "world:\n"                                                      // 3
      "  obstacles:\n"                                                // 4
      "    - {shape: cylinder, xy: [1, 1], radius: 0, height: 1}\n"   // 5
      "    - {shape: box, xy: [2, 2], size: [1, 1], height: .inf}\n"  // 6
      "robot: {start: [0, 0, 0], speed: 3}\n"                         // 7
      "goals: [{time: 0, pose: [1, 1, 0]}]\n";                        // 8
  const Result<Scenario> r = ParseScenario(text, "multi.yaml");
  ASSERT_FALSE(r.ok());
  for (const char* expected :
       {"multi.yaml:1: name: must match", "multi.yaml:2: duration: must be > 0, got -5",
        "multi.yaml:5: world.obstacles[0].radius: must be > 0, got 0",
        "multi.yaml:6: world.obstacles[1].height: must be a finite number",
        "multi.yaml:7: robot.speed: unknown key"}) {
    EXPECT_NE(r.error().find(expected), std::string::npos) << expected << "\nin:\n" << r.error();
  }
}

TEST(MalformedScenarioTable, MissingFileNamesTheFile) {
  const Result<Scenario> r = LoadScenario("/nonexistent/dir/nothing.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind("/nonexistent/dir/nothing.yaml: ", 0), 0u) << r.error();
}

TEST(MalformedScenarioTable, EmptyTextIsRejected) {
  const Result<Scenario> r = ParseScenario("", "empty.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("empty.yaml"), std::string::npos) << r.error();
}

}  // namespace
}  // namespace bipednav::sim
