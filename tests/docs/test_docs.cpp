// The documentation checked against the code it describes (see CMakeLists.txt here): a clone
// must document itself, and a reference page that drifts from the program fails the suite.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sim/metrics/run_metrics.hpp"
#include "tests/cli/run_bipednav.hpp"
#include "tests/docs/markdown_blocks.hpp"

namespace bipednav {
namespace {

namespace fs = std::filesystem;

const std::string kSourceDir = BIPEDNAV_SOURCE_DIR;

std::string Doc(const std::string& relative) { return docs::ReadTextFile(kSourceDir + "/" + relative); }

std::string Lines(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += "  " + i + "\n";
  return s;
}

/// The repository's files, relative to the source folder: tracked ones and new ones git does not
/// ignore (`git ls-files --cached --others --exclude-standard`), or, in a tree without git (a
/// source archive), every file outside .git, node_modules and build* folders.
std::vector<std::string> RepositoryFiles() {
  std::vector<std::string> files;
  const Outcome git = RunShell("git -C " + ShellQuote(kSourceDir) + " ls-files --cached --others --exclude-standard");
  if (git.exit_code == 0 && !git.out.empty()) {
    std::istringstream in(git.out);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty()) files.push_back(line);
    }
    return files;
  }
  for (auto it = fs::recursive_directory_iterator(kSourceDir); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == ".git" || name == "node_modules" || name.rfind("build", 0) == 0)) {
      it.disable_recursion_pending();
    } else if (it->is_regular_file()) {
      files.push_back(fs::relative(it->path(), kSourceDir).string());
    }
  }
  return files;
}

TEST(Docs, NoFileCitesTheDesignNotesOutsideTheRepository) {
  // Spelled in two pieces so that this file does not name it.
  const std::string design_notes = std::string("DESIGN") + ".md";
  const std::vector<std::string> files = RepositoryFiles();
  ASSERT_GT(files.size(), 100u) << "the repository's file list looks wrong";
  std::vector<std::string> citing;
  for (const std::string& file : files) {
    if (file == "docs/STATUS.md") continue;  // the session log may tell where things came from
    if (docs::ReadTextFile(kSourceDir + "/" + file).find(design_notes) != std::string::npos) citing.push_back(file);
  }
  EXPECT_TRUE(citing.empty()) << "these files cite " << design_notes
                              << ", which a clone does not have; cite the docs/ page that holds the fact "
                                 "(scenario-format.md, cli.md, metrics.md, architecture.md):\n"
                              << Lines(citing);
}

TEST(Docs, ScenarioFormatExamplePassesCheckAndItsOverridesApply) {
  const std::vector<std::string> blocks = docs::FencedBlocks(Doc("docs/scenario-format.md"), "yaml");
  ASSERT_FALSE(blocks.empty()) << "docs/scenario-format.md has no ```yaml block";
  const std::string file = ::testing::TempDir() + "/doc_example_" + std::to_string(getpid()) + ".yaml";
  {
    std::ofstream out(file);
    out << blocks.front();
  }
  const Outcome check = RunBipednav("check " + ShellQuote(file));
  const Outcome config = RunBipednav("config " + ShellQuote(file));
  std::remove(file.c_str());
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find(": OK"), std::string::npos) << check.out;
  EXPECT_EQ(config.exit_code, 0) << config.err;
  // The example's nav: and sensors: overrides reach the parameters.
  EXPECT_NE(config.out.find("  max_vel_x: 0.4  #"), std::string::npos) << config.out;
  EXPECT_NE(config.out.find("    fix_min_stddev_xy: 0.05  #"), std::string::npos) << config.out;
  EXPECT_NE(config.out.find("    width: 212  #"), std::string::npos) << config.out;
  EXPECT_NE(config.out.find("    scale_error_stddev: 0.02  #"), std::string::npos) << config.out;
}

/// The subcommands `bipednav --help` lists.
std::vector<std::string> Subcommands() {
  const Outcome help = RunBipednav("--help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
  std::vector<std::string> names;
  std::istringstream in(help.out);
  std::string line;
  bool listing = false;
  while (std::getline(in, line)) {
    if (line == "Subcommands:") {
      listing = true;
    } else if (listing && line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ') {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    } else if (listing && line.empty()) {
      listing = false;
    }
  }
  return names;
}

/// The long options of a `--help` text: the first word of each option line, e.g. "-v,--verbose".
std::vector<std::string> LongOptions(const std::string& help) {
  std::vector<std::string> options;
  std::istringstream in(help);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t start = line.find_first_not_of(' ');
    if (start != 2 || line[start] != '-') continue;  // option lines are indented by two spaces
    std::istringstream names(line.substr(start, line.find(' ', start) - start));
    std::string name;
    while (std::getline(names, name, ',')) {
      if (name.rfind("--", 0) == 0 && name != "--help") options.push_back(name);
    }
  }
  return options;
}

TEST(Docs, CliDocNamesEverySubcommandAndOption) {
  const std::string doc = Doc("docs/cli.md");
  ASSERT_FALSE(doc.empty());
  const std::vector<std::string> subcommands = Subcommands();
  ASSERT_GE(subcommands.size(), 4u);
  std::vector<std::string> missing;
  for (const std::string& option : LongOptions(RunBipednav("--help").out)) {
    if (doc.find("`" + option) == std::string::npos) missing.push_back("bipednav " + option);
  }
  for (const std::string& sub : subcommands) {
    if (doc.find("## `bipednav " + sub) == std::string::npos) missing.push_back("section ## `bipednav " + sub + " ...`");
    const Outcome help = RunBipednav(sub + " --help");
    EXPECT_EQ(help.exit_code, 0) << sub << ": " << help.err;
    const std::vector<std::string> options = LongOptions(help.out);
    if (sub == "run") {
      EXPECT_GT(options.size(), 15u) << help.out;  // the parser above sees them
    }
    for (const std::string& option : options) {
      if (doc.find("`" + option) == std::string::npos) missing.push_back("bipednav " + sub + " " + option);
    }
  }
  EXPECT_TRUE(missing.empty()) << "docs/cli.md does not document (as `--option ...`):\n" << Lines(missing);
}

void CollectKeys(const nlohmann::json& j, std::set<std::string>& keys) {
  for (const auto& item : j.items()) {
    keys.insert(item.key());
    if (item.value().is_object()) CollectKeys(item.value(), keys);
  }
}

TEST(Docs, MetricsDocNamesEveryKey) {
  std::set<std::string> keys;
  sim::RunMetrics metrics;
  metrics.timing_ms["sensor_simulation"] = sim::TimingSummary{};
  CollectKeys(nlohmann::json::parse(sim::ToJson(metrics)), keys);
  // The committed baselines are real runs' files: they hold every stage name of timing_ms.
  for (const auto& entry : fs::directory_iterator(kSourceDir + "/tests/baselines")) {
    if (entry.path().extension() == ".json") CollectKeys(nlohmann::json::parse(docs::ReadTextFile(entry.path().string())), keys);
  }
  ASSERT_GT(keys.size(), 30u);
  const std::string doc = Doc("docs/metrics.md");
  std::vector<std::string> missing;
  for (const std::string& key : keys) {
    if (doc.find("`" + key + "`") == std::string::npos) missing.push_back(key);
  }
  EXPECT_TRUE(missing.empty()) << "docs/metrics.md does not document these metrics keys:\n" << Lines(missing);
}

// The targets of the markdown links `](target)` in `prose` (no whitespace or ')' inside; plain
// parsing: GCC 12's <regex> does not build under the sanitizer job's -Werror).
std::vector<std::string> LinkTargets(const std::string& prose) {
  std::vector<std::string> targets;
  for (std::size_t at = prose.find("]("); at != std::string::npos; at = prose.find("](", at + 2)) {
    const std::size_t begin = at + 2;
    std::size_t end = begin;
    while (end < prose.size() && prose[end] != ')' && !std::isspace(static_cast<unsigned char>(prose[end]))) ++end;
    if (end > begin && end < prose.size() && prose[end] == ')') targets.push_back(prose.substr(begin, end - begin));
  }
  return targets;
}

TEST(Docs, RelativeLinksBetweenDocumentsResolve) {
  std::vector<std::string> broken;
  int links = 0;
  for (const std::string& file : RepositoryFiles()) {
    if (fs::path(file).extension() != ".md") continue;
    const std::string prose = docs::OutsideFencedBlocks(docs::ReadTextFile(kSourceDir + "/" + file));
    for (const std::string& link : LinkTargets(prose)) {
      std::string target = link;
      if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0 || target[0] == '#') continue;
      target = target.substr(0, target.find('#'));
      ++links;
      const fs::path resolved = fs::path(kSourceDir) / fs::path(file).parent_path() / target;
      if (!fs::exists(resolved)) broken.push_back(file + ": " + link);
    }
  }
  EXPECT_GT(links, 20);
  EXPECT_TRUE(broken.empty()) << "links to files that do not exist:\n" << Lines(broken);
}

}  // namespace
}  // namespace bipednav
