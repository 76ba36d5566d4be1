// Seeded random mutations of valid scenario files: the loader never crashes or throws, and every
// rejection names the source. (A deterministic stand-in for a fuzz target.)
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "sim/scenario/scenario_loader.hpp"

namespace bipednav::sim {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Mutate(std::string text, std::mt19937_64& rng) {
  static const std::string kAlphabet = "{}[]:,-#.0123456789 \n\tabxyz'\"!&*|>~";
  std::uniform_int_distribution<int> count(1, 4);
  const int n = count(rng);
  for (int i = 0; i < n && !text.empty(); ++i) {
    std::uniform_int_distribution<std::size_t> pos(0, text.size() - 1);
    std::uniform_int_distribution<std::size_t> pick(0, kAlphabet.size() - 1);
    const std::size_t at = pos(rng);
    switch (rng() % 3) {
      case 0:
        text.erase(at, 1 + rng() % 8);
        break;
      case 1:
        text.insert(at, 1, kAlphabet[pick(rng)]);
        break;
      default:
        text[at] = kAlphabet[pick(rng)];
        break;
    }
  }
  return text;
}

TEST(ScenarioRobustness, MutatedFilesNeverCrashAndErrorsNameTheSource) {
  std::mt19937_64 rng(2024);
  int rejected = 0;
  for (const char* file : {"paper_sim_static.yaml", "paper_sim_dynamic.yaml",
                           "paper_hw_static.yaml", "paper_hw_dynamic.yaml"}) {
    const std::string text = ReadFile(std::string(BIPEDNAV_SOURCE_DIR) + "/scenarios/" + file);
    ASSERT_FALSE(text.empty()) << file;
    for (int i = 0; i < 400; ++i) {
      const Result<Scenario> r = ParseScenario(Mutate(text, rng), "mutant.yaml");
      if (!r.ok()) {
        ++rejected;
        EXPECT_EQ(r.error().rfind("mutant.yaml", 0), 0u) << r.error();
      }
    }
  }
  EXPECT_GT(rejected, 100);  // the mutations do break files
}

}  // namespace
}  // namespace bipednav::sim
