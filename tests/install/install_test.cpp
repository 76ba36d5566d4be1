// The installed program, as a user on another machine gets it: the ctest fixture install.stage
// ran `DESTDIR=STAGE cmake --install BUILD --prefix /opt/bipednav`; each test copies the
// installed tree to a fresh folder elsewhere (relocation) and runs it from a third folder with
// BIPEDNAV_DATA_DIR unset. Nothing of the repository is moved: that the installed program never
// reads the source tree's models/ (which stay in place) is shown by deleting the *installed*
// models, which must then fail with exit 2 naming the installed folder.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/run_bipednav.hpp"
#include "tests/install/test_files.hpp"

namespace bipednav {
namespace {
namespace fs = std::filesystem;

const fs::path kSource = BIPEDNAV_SOURCE_DIR;
const fs::path kInstalled = fs::path(BIPEDNAV_INSTALL_STAGE) / fs::path(BIPEDNAV_INSTALL_PREFIX).relative_path();

/// A scenario of the installed program's own, cut short: the same world, `duration` seconds.
std::string ShortScenario(const fs::path& data_dir, const std::string& file, double duration) {
  const std::string text = ReadFileBytes(data_dir / "scenarios" / file);
  const std::regex line("^duration:.*$", std::regex::multiline);
  EXPECT_TRUE(std::regex_search(text, line)) << file;
  return std::regex_replace(text, line, "duration: " + std::to_string(duration));
}

/// The installed tree copied to a fresh folder, and a separate working folder.
class InstalledProgram : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::is_directory(kInstalled)) << kInstalled << " missing: run the install.stage test first";
    fs::create_directories(prefix().parent_path());
    fs::copy(kInstalled, prefix(), fs::copy_options::recursive);
    fs::create_directories(work());
    unsetenv("BIPEDNAV_DATA_DIR");
  }
  fs::path prefix() const { return root_.path() / "relocated" / "bipednav"; }
  fs::path data_dir() const { return prefix() / "share" / "bipednav"; }
  fs::path work() const { return root_.path() / "work"; }
  /// Runs the relocated program with ARGS (shell words) from the working folder.
  Outcome Run(const std::string& args) const {
    return RunShell("cd " + ShellQuote(work().string()) + " && " + ShellQuote((prefix() / "bin" / "bipednav").string()) +
                    " " + args);
  }

  TempFolder root_{"bipednav_install_test"};
};

TEST(InstalledTree, HoldsTheProgramTheDataAsInTheSourceTreeAndTheDocs) {
  const fs::path program = kInstalled / "bin" / "bipednav";
  ASSERT_TRUE(fs::is_regular_file(program));
  EXPECT_NE(fs::status(program).permissions() & fs::perms::owner_exec, fs::perms::none);
  EXPECT_EQ(FilesUnder(kInstalled / "bin"), std::set<std::string>{"bipednav"}) << "no build-tree pointer file installed";

  // The data folder mirrors models/, scenarios/ and tools/card/ of the source tree, byte for byte.
  const fs::path data = kInstalled / "share" / "bipednav";
  std::set<std::string> expected;
  for (const char* folder : {"models", "scenarios", "tools/card"}) {
    for (const std::string& f : FilesUnder(kSource / folder)) expected.insert((fs::path(folder) / f).string());
  }
  EXPECT_EQ(FilesUnder(data), expected);
  for (const std::string& f : expected) {
    EXPECT_EQ(ReadFileBytes(data / f), ReadFileBytes(kSource / f)) << f;
  }

  const fs::path doc = kInstalled / "share" / "doc" / "bipednav";
  EXPECT_EQ(ReadFileBytes(doc / "README.md"), ReadFileBytes(kSource / "README.md"));
  for (const std::string& f : FilesUnder(kSource / "docs")) {
    EXPECT_EQ(ReadFileBytes(doc / "docs" / f), ReadFileBytes(kSource / "docs" / f)) << f;
  }
}

TEST(InstalledTree, ProgramHoldsNoPathOfTheSourceOrBuildTree) {
  const std::string bytes = ReadFileBytes(kInstalled / "bin" / "bipednav");
  ASSERT_GT(bytes.size(), 100000u);
  for (const std::string& path : {kSource.string(), std::string(BIPEDNAV_BINARY_DIR)}) {
    EXPECT_EQ(bytes.find(path), std::string::npos) << "the installed program contains " << path;
  }
}

TEST_F(InstalledProgram, InfoNamesTheRelocatedDataFolder) {
  const Outcome o = Run("info");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(Contains(o.out, "data_dir: \"" + data_dir().string() + "\"")) << o.out;
  EXPECT_TRUE(Contains(o.out, "data_dir_found_by: \"installed layout\"")) << o.out;
  EXPECT_TRUE(Contains(o.out, "program: \"" + (prefix() / "bin" / "bipednav").string() + "\"")) << o.out;
  const Outcome only = Run("info --data-dir");
  EXPECT_EQ(only.exit_code, 0) << only.err;
  EXPECT_EQ(only.out, data_dir().string() + "\n");
}

TEST_F(InstalledProgram, VersionNamesTheVersionAndARevisionOfThisRepository) {
  const Outcome o = Run("--version");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, RunBipednav("--version").out) << "the installed program is the build's";
  std::smatch m;
  const std::string version = std::regex_replace(BIPEDNAV_VERSION, std::regex("\\."), "\\.");
  ASSERT_TRUE(std::regex_match(o.out, m, std::regex("bipednav " + version + " \\(revision ([0-9a-f]{12}|unknown)(-dirty)?\\)\n")))
      << o.out;
  // Independent truth: git. The build recorded a commit of this repository (HEAD when it was
  // built, which a later commit may have moved on from), or "unknown" outside a git work tree.
  const Outcome top = RunShell("git -C " + ShellQuote(kSource.string()) + " rev-parse --show-toplevel");
  const bool is_git_top = top.exit_code == 0 && fs::equivalent(top.out.substr(0, top.out.find('\n')), kSource);
  if (!is_git_top) {
    EXPECT_EQ(m[1], "unknown");
    return;
  }
  const Outcome commit = RunShell("git -C " + ShellQuote(kSource.string()) + " cat-file -t " + m[1].str());
  EXPECT_EQ(commit.out, "commit\n") << m[1] << " is not a commit of " << kSource << ": " << commit.err;
}

TEST_F(InstalledProgram, RunsAShortScenarioFromAnotherFolderAndWritesMetrics) {
  WriteFileBytes(work() / "short.yaml", ShortScenario(data_dir(), "paper_sim_dynamic.yaml", 4.0));
  const Outcome o = Run("run short.yaml --metrics metrics.json --card card.png --no-progress");
  ASSERT_TRUE(o.exit_code == 0 || o.exit_code == 1) << o.exit_code << "\n" << o.err;
  ASSERT_TRUE(fs::exists(work() / "metrics.json")) << o.err;
  EXPECT_TRUE(fs::exists(work() / "card.png")) << "the installed plotting script drew no card: " << o.err;
  const auto m = nlohmann::json::parse(ReadFileBytes(work() / "metrics.json"));
  EXPECT_EQ(m["scenario"], "paper_sim_dynamic");
  EXPECT_EQ(m["outcome"], "timeout") << m.dump(2);  // 4 s is too short to cross the room
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NEAR(m["sim_time_s"].get<double>(), 4.0, 0.05);
  EXPECT_GT(m["path_length_m"].get<double>(), 0.1) << "the robot walked";
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["localization"]["source"], "loam");
}

TEST_F(InstalledProgram, RunsWithTheSourceTreesModelsHidden) {
  // An empty tmpfs over the source tree's models/, in a mount namespace of the run's own: it
  // vanishes with the process, so the repository is never left changed, whatever happens.
  const std::string models = (kSource / "models").string();
  const std::string hide = "unshare --mount --propagation private sh -c 'mount -t tmpfs tmpfs \"$1\" && shift && \"$@\"' sh " +
                           ShellQuote(models) + " ";
  if (RunShell(hide + "true").exit_code != 0) GTEST_SKIP() << "no mount namespaces here (needs root or CAP_SYS_ADMIN)";
  EXPECT_NE(RunShell(hide + "test -e " + ShellQuote(models + "/digit.xml")).exit_code, 0) << "hidden inside";
  WriteFileBytes(work() / "short.yaml", ShortScenario(data_dir(), "paper_sim_dynamic.yaml", 2.0));
  const Outcome o = RunShell(hide + "sh -c 'cd \"$1\" && \"$2\" run short.yaml --metrics metrics.json --no-progress' sh " +
                             ShellQuote(work().string()) + " " + ShellQuote((prefix() / "bin" / "bipednav").string()));
  EXPECT_EQ(o.exit_code, 1) << o.err;  // timeout
  ASSERT_TRUE(fs::exists(work() / "metrics.json")) << o.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFileBytes(work() / "metrics.json"))["outcome"], "timeout");
  EXPECT_TRUE(fs::exists(kSource / "models" / "digit.xml")) << "visible again outside the run";
}

TEST_F(InstalledProgram, WithoutItsModelsFailsNamingWhereItLookedAndIgnoresTheSourceTree) {
  ASSERT_TRUE(fs::exists(kSource / "models" / "digit.xml")) << "the source tree's models are in place";
  WriteFileBytes(work() / "short.yaml", ShortScenario(data_dir(), "paper_sim_dynamic.yaml", 1.0));
  fs::remove_all(data_dir() / "models");
  const Outcome o = Run("run short.yaml --metrics metrics.json --no-progress");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_TRUE(Contains(o.err, "cannot find the data folder")) << o.err;
  EXPECT_TRUE(Contains(o.err, data_dir().string() + " has no models/digit.xml")) << o.err;
  EXPECT_TRUE(Contains(o.err, "BIPEDNAV_DATA_DIR")) << o.err;
  EXPECT_FALSE(fs::exists(work() / "metrics.json"));
  EXPECT_EQ(Run("info").exit_code, 2);
}

TEST_F(InstalledProgram, DataDirVariableOverridesTheInstalledLayoutWithoutFallback) {
  const fs::path other = root_.path() / "other_data";
  fs::copy(data_dir(), other, fs::copy_options::recursive);
  fs::remove_all(data_dir() / "models");
  const Outcome o = Run("info --data-dir");
  EXPECT_EQ(o.exit_code, 2);
  const Outcome set = RunShell("BIPEDNAV_DATA_DIR=" + ShellQuote(other.string()) + " " +
                               ShellQuote((prefix() / "bin" / "bipednav").string()) + " info --data-dir");
  EXPECT_EQ(set.exit_code, 0) << set.err;
  EXPECT_EQ(set.out, other.string() + "\n");

  fs::copy(other / "models", data_dir() / "models", fs::copy_options::recursive);
  const Outcome wrong = RunShell("BIPEDNAV_DATA_DIR=/nonexistent/bipednav " +
                                 ShellQuote((prefix() / "bin" / "bipednav").string()) + " info");
  EXPECT_EQ(wrong.exit_code, 2) << "a wrong BIPEDNAV_DATA_DIR is an error even where the installed data exists";
  EXPECT_TRUE(Contains(wrong.err, "BIPEDNAV_DATA_DIR=/nonexistent/bipednav")) << wrong.err;
}

}  // namespace
}  // namespace bipednav
