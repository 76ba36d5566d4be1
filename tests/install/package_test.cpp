// The Debian package, read with Debian's own tools: the ctest fixture install.package ran
// `cpack -G DEB` on the build tree; dpkg-deb lists and labels it, readelf + ldd + dpkg -S give
// the packages of the libraries the packaged program links (independent of dpkg-shlibdeps,
// which wrote Depends), apt-get resolves it against this system, and the extracted program
// finds its data where the package put it.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/run_bipednav.hpp"
#include "tests/install/test_files.hpp"

namespace bipednav {
namespace {
namespace fs = std::filesystem;

const fs::path kSource = BIPEDNAV_SOURCE_DIR;

std::string Trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  const auto b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Runs a command that must succeed and returns its stdout.
std::string Output(const std::string& command) {
  const Outcome o = RunShell(command);
  EXPECT_EQ(o.exit_code, 0) << command << "\n" << o.err;
  return o.out;
}

fs::path ThePackage() {
  const std::string arch = Trimmed(Output("dpkg --print-architecture"));
  return fs::path(BIPEDNAV_PACKAGE_DIR) / ("bipednav_" + std::string(BIPEDNAV_VERSION) + "_" + arch + ".deb");
}

std::string Field(const std::string& name) {
  return Trimmed(Output("dpkg-deb --field " + ShellQuote(ThePackage().string()) + " " + name));
}

/// Package names in a Depends field ("a (>= 1), b | c" -> {a, b, c}).
std::set<std::string> DependedOn(const std::string& depends) {
  std::set<std::string> names;
  std::string item;
  std::istringstream in(depends);
  while (std::getline(in, item, ',')) {
    std::istringstream alternatives(item);
    for (std::string alt; std::getline(alternatives, alt, '|');) {
      std::istringstream words(alt);
      std::string name;
      words >> name;
      if (!name.empty()) names.insert(name);
    }
  }
  return names;
}

/// The package owning a library file (Debian 12 merges /lib into /usr/lib; dpkg may know either).
std::string OwnerOf(const fs::path& library) {
  std::vector<std::string> candidates = {library.string(), fs::canonical(library).string()};
  for (const std::string& c : std::vector<std::string>(candidates)) {
    if (c.rfind("/usr/lib/", 0) == 0) candidates.push_back(c.substr(4));
    if (c.rfind("/lib/", 0) == 0) candidates.push_back("/usr" + c);
  }
  for (const std::string& c : candidates) {
    const Outcome o = RunShell("dpkg -S " + ShellQuote(c));
    if (o.exit_code == 0) return Trimmed(o.out.substr(0, o.out.find_first_of(":,")));
  }
  ADD_FAILURE() << "no package owns " << library;
  return "";
}

class Package : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(fs::is_regular_file(ThePackage())) << ThePackage() << " missing: run install.package first"; }
};

TEST_F(Package, IsLabelledForDebian) {
  EXPECT_EQ(Field("Package"), "bipednav");
  EXPECT_EQ(Field("Version"), BIPEDNAV_VERSION);
  EXPECT_EQ(Field("Architecture"), Trimmed(Output("dpkg --print-architecture")));
  EXPECT_FALSE(Field("Maintainer").empty());
  const std::string description = Field("Description");
  EXPECT_TRUE(Contains(description, "bipedal")) << description;
  EXPECT_FALSE(Contains(description, ";")) << "one text, not a CMake list: " << description;
}

TEST_F(Package, HoldsTheProgramTheDataAndTheDocsUnderUsr) {
  std::set<std::string> files;
  for (const std::string& line : Lines(Output("dpkg-deb --contents " + ShellQuote(ThePackage().string())))) {
    if (line.empty() || line[0] == 'd') continue;  // directories
    const std::string path = line.substr(line.rfind(' ') + 1);
    EXPECT_EQ(path.rfind("./usr/", 0), 0u) << path;
    files.insert(path);
  }
  std::set<std::string> expected = {"./usr/bin/bipednav", "./usr/share/doc/bipednav/README.md",
                                    "./usr/share/doc/bipednav/CONTRIBUTING.md"};
  for (const char* folder : {"models", "scenarios", "tools/card"}) {
    for (const std::string& f : FilesUnder(kSource / folder)) expected.insert("./usr/share/bipednav/" + std::string(folder) + "/" + f);
  }
  for (const std::string& f : FilesUnder(kSource / "docs")) expected.insert("./usr/share/doc/bipednav/docs/" + f);
  EXPECT_EQ(files, expected);
}

TEST_F(Package, RecommendsMatplotlibForRunCards) {
  EXPECT_EQ(Field("Recommends"), "python3-matplotlib");
}

TEST_F(Package, DependsOnThePackageOfEveryLibraryTheProgramLinks) {
  TempFolder root("bipednav_package_test");
  Output("dpkg-deb --extract " + ShellQuote(ThePackage().string()) + " " + ShellQuote(root.path().string()));
  const std::string program = (root.path() / "usr" / "bin" / "bipednav").string();
  const std::set<std::string> depends = DependedOn(Field("Depends"));
  ASSERT_FALSE(depends.empty());

  // NEEDED entries of the program, resolved to files by the dynamic loader (ldd).
  std::set<std::string> needed;
  for (const std::string& line : Lines(Output("readelf --dynamic " + ShellQuote(program)))) {
    const auto open = line.find("Shared library: [");
    if (open != std::string::npos) needed.insert(line.substr(open + 17, line.find(']') - open - 17));
  }
  ASSERT_TRUE(needed.count("libmujoco.so.2.2.2")) << "the program links MuJoCo";
  std::set<std::string> owners;
  for (const std::string& line : Lines(Output("ldd " + ShellQuote(program)))) {
    const auto arrow = line.find(" => ");
    if (arrow == std::string::npos) continue;
    const std::string name = Trimmed(line.substr(0, arrow));
    if (!needed.count(name)) continue;  // pulled in by another library
    const std::string file = line.substr(arrow + 4, line.find(" (") - arrow - 4);
    ASSERT_NE(file, "not found") << name;
    owners.insert(OwnerOf(file));
  }
  EXPECT_GE(owners.size(), 10u);
  for (const std::string& owner : owners) {
    EXPECT_TRUE(depends.count(owner)) << owner << " (owns a library the program links) is not in Depends: "
                                      << Field("Depends");
  }
}

TEST_F(Package, AptResolvesItOnThisSystem) {
  // A simulation: apt checks the Depends against this machine's packages and installs nothing.
  const Outcome o = RunShell("apt-get install --simulate --no-install-recommends " + ShellQuote(ThePackage().string()));
  EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
  EXPECT_TRUE(Contains(o.out, "Inst bipednav")) << o.out;
}

TEST_F(Package, ExtractedProgramFindsTheDataThePackageHolds) {
  TempFolder root("bipednav_package_test");
  Output("dpkg-deb --extract " + ShellQuote(ThePackage().string()) + " " + ShellQuote(root.path().string()));
  const Outcome o = RunShell("env -u BIPEDNAV_DATA_DIR " + ShellQuote((root.path() / "usr" / "bin" / "bipednav").string()) +
                             " info --data-dir");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, (root.path() / "usr" / "share" / "bipednav").string() + "\n");
}

}  // namespace
}  // namespace bipednav
