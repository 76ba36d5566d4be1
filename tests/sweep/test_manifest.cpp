// The sweep manifest reader: every form of entry, and malformed manifests rejected with
// FILE:LINE: KEY.PATH: what is wrong (all problems at once).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "tests/sweep/sweep_test_util.hpp"
#include "tools/sweep/manifest.hpp"

namespace bipednav::sweep {
namespace {

/// Stands in for the run parameter table: nav.max_vel_x takes numbers in (0, 2], sensors.depth.width
/// integers in [16, 4096].
void Check(const std::string& key, const sim::yaml::Field& value, sim::yaml::Diagnostics& diag) {
  if (key == "sensors.depth.width") {
    sim::yaml::ReadInteger(value, 16, 4096, diag);
  } else if (key == "nav.max_vel_x") {
    sim::yaml::ReadPositive(value, 2.0, "m/s", diag);
  } else {
    diag.Add(value.line, value.path, "unknown parameter (bipednav config lists them)");
  }
}

struct Fixture {
  std::filesystem::path dir = FreshDir();
  Fixture() {
    WriteText(dir / "worlds" / "a.yaml", "x");
    WriteText(dir / "worlds" / "b.yaml", "x");
  }
  Result<SweepManifest> Load(const std::string& text) const {
    WriteText(dir / "m.yaml", text);
    return LoadManifest((dir / "m.yaml").string(), Check);
  }
  std::string Errors(const std::string& text) const {
    auto m = Load(text);
    EXPECT_FALSE(m) << text;
    return m ? std::string() : m.error();
  }
};

TEST(Manifest, ReadsEveryForm) {
  Fixture f;
  auto m = f.Load(R"(name: forest_vs_speed
description: a test
scenarios:
  - "worlds/*.yaml"
  - {glob: "worlds/a.yaml", family: paper}
  - {generate: forest, count: 20, seed: 1, difficulty: [0.2, 0.5, 0.8]}
  - {generate: open, count: 2, difficulty: 1}
seeds: [1, 2, 3]
parameters:
  nav.max_vel_x: [0.4, 0.6]
  sensors.depth.width: 212
)");
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(m->name, "forest_vs_speed");
  ASSERT_EQ(m->scenarios.size(), 4u);
  EXPECT_FALSE(m->scenarios[0].generated);
  EXPECT_EQ(m->scenarios[0].glob.pattern, "worlds/*.yaml");
  EXPECT_EQ(m->scenarios[1].glob.family, "paper");
  EXPECT_EQ(m->scenarios[2].generate.family, sim::WorldFamily::kForest);
  EXPECT_EQ(m->scenarios[2].generate.count, 20);
  EXPECT_EQ(m->scenarios[2].generate.difficulty_pct, (std::vector<int>{20, 50, 80}));
  EXPECT_EQ(m->scenarios[2].line, 6);
  EXPECT_EQ(m->scenarios[3].generate.seed, 0u);
  EXPECT_EQ(m->scenarios[3].generate.difficulty_pct, std::vector<int>{100});
  EXPECT_EQ(m->seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  ASSERT_EQ(m->parameters.size(), 2u);
  EXPECT_EQ(m->parameters[0].key, "nav.max_vel_x");
  EXPECT_EQ(m->parameters[0].values, (std::vector<nlohmann::json>{0.4, 0.6}));
  EXPECT_EQ(m->parameters[1].values, std::vector<nlohmann::json>{212});
  EXPECT_EQ(m->folder, f.dir);
}

TEST(Manifest, NamesFileLineAndKeyOfEveryProblem) {
  Fixture f;
  const std::string e = f.Errors(R"(name: Bad-Name
scenarios:
  - "nothing/*.yaml"
  - {generate: jungle, count: 0, difficulty: [0.2, 1.5, 0.333, 0.2]}
  - {glob: "worlds/*.yaml", colour: red}
  - [1, 2]
seeds: [1, "2", -3, 1]
parameters:
  nav.max_vel_x: [0.4, fast, 0.4]
  nav.nope: 1
  max_vel_x: 1
  sensors.depth.width: [[1]]
extra: 1
)");
  const std::string m = (f.dir / "m.yaml").string();
  for (const std::string& want : std::vector<std::string>{
       m + ":1: name: must match [a-z0-9_]+, got 'Bad-Name'",
        m + ":3: scenarios[0]: 'nothing/*.yaml' matches no file",
        m + ":4: scenarios[1].generate: unknown scenario family 'jungle'",
        m + ":4: scenarios[1].count: must be in [1, 100000], got 0",
        m + ":4: scenarios[1].difficulty[1]: the difficulty must be in [0, 1], got 1.5",
        m + ":4: scenarios[1].difficulty[2]: the difficulty goes in steps of 0.01",
        m + ":4: scenarios[1].difficulty[3]: repeats difficulty 0.2",
        m + ":5: scenarios[2].colour: unknown key (allowed here: glob, family)",
        m + ":6: scenarios[3]: expected a glob or {generate: KIND, count: N, ...}, got a list of 2",
        m + ":7: seeds[1]: expected a non-negative integer, got the string '2'",
        m + ":7: seeds[2]: expected a non-negative integer, got '-3'",
        m + ":7: seeds[3]: repeats seed 1",
        m + ":9: parameters.nav.max_vel_x[1]: expected a number, got 'fast'",
        m + ":9: parameters.nav.max_vel_x[2]: repeats the value 0.4",
        m + ":10: parameters.nav.nope: unknown parameter",
        m + ":11: parameters.max_vel_x: expected a key under nav. or sensors.",
        m + ":12: parameters.sensors.depth.width[0]: expected a number, true/false or a word, got a list of 1",
        m + ":13: extra: unknown key"}) {
    EXPECT_NE(e.find(want), std::string::npos) << "missing: " << want << "\nin:\n" << e;
  }
}

TEST(Manifest, RequiredKeysSyntaxAndEmptyLists) {
  Fixture f;
  EXPECT_NE(f.Errors("description: x\n").find("scenarios: required key missing"), std::string::npos);
  EXPECT_NE(f.Errors("description: x\n").find("name: required key missing"), std::string::npos);
  EXPECT_NE(f.Errors("name: a\nscenarios: []\n").find(":2: scenarios: expected at least one entry"), std::string::npos);
  EXPECT_NE(f.Errors("name: a\nscenarios: [\"worlds/*.yaml\"]\nseeds: []\n").find("seeds: expected at least one seed"),
            std::string::npos);
  EXPECT_NE(f.Errors("name: a\nscenarios: [\n").find("invalid YAML"), std::string::npos);
  EXPECT_NE(f.Errors("- 1\n").find("expected a map"), std::string::npos);
  auto missing = LoadManifest((f.dir / "absent.yaml").string(), Check);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("absent.yaml: cannot read the manifest"), std::string::npos);
}

TEST(Manifest, ReadUnderTheScenarioFileLimits) {
  Fixture f;
  const std::string m = (f.dir / "m.yaml").string();
  // Larger than a scenario file may be.
  EXPECT_NE(f.Errors("name: a\ndescription: \"" + std::string(kMaxManifestFileBytes, 'x') + "\"\n")
                .find(m + ": cannot read the manifest: it has"),
            std::string::npos);
  // An alias bomb is refused before it expands.
  std::string bomb = "name: a\nscenarios: [\"worlds/*.yaml\"]\nx0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 7; ++i) {
    bomb += "x" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) bomb += (k ? ", *a" : "*a") + std::to_string(i - 1);
    bomb += "]\n";
  }
  EXPECT_NE(f.Errors(bomb).find(m + ":"), std::string::npos);
  EXPECT_EQ(f.Errors(bomb).find("unknown key"), std::string::npos) << "refused before the keys are read";
  // Lists and the grid are bounded.
  std::string seeds = "name: a\nscenarios: [\"worlds/*.yaml\"]\nseeds: [0";
  for (std::size_t i = 1; i <= kMaxSeeds; ++i) seeds += ", " + std::to_string(i);
  EXPECT_NE(f.Errors(seeds + "]\n").find(m + ":3: seeds: at most 10000 entries, got 10001"), std::string::npos);
  std::string grid = "name: a\nscenarios: [\"worlds/*.yaml\"]\nparameters:\n";
  grid += "  nav.max_vel_x: [";
  for (int i = 1; i <= 200; ++i) grid += (i > 1 ? ", " : "") + std::to_string(i / 100.0);
  grid += "]\n  sensors.depth.width: [";
  for (int i = 16; i < 76; ++i) grid += (i > 16 ? ", " : "") + std::to_string(i);
  EXPECT_NE(f.Errors(grid + "]\n").find(m + ":5: parameters.sensors.depth.width: the grid would have more than 10000"),
            std::string::npos);
  // A FIFO is refused at once, without waiting for a writer.
  const std::filesystem::path fifo = f.dir / "fifo.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  auto from_fifo = LoadManifest(fifo.string(), Check);
  ASSERT_FALSE(from_fifo);
  EXPECT_NE(from_fifo.error().find("it is a FIFO"), std::string::npos) << from_fifo.error();
}

TEST(Manifest, ParameterValuesKeepTheirTypes) {
  EXPECT_EQ(ParameterText(nlohmann::json(0.4)), "0.4");
  EXPECT_EQ(ParameterText(nlohmann::json(true)), "true");
  EXPECT_EQ(ParameterText(nlohmann::json("ground_truth")), "ground_truth");
  EXPECT_EQ(ParameterText(nlohmann::json(848)), "848");
}

}  // namespace
}  // namespace bipednav::sweep
