// Fuzz target: the sweep manifest reader (tools/sweep/manifest.hpp) as `bipednav sweep` runs it,
// parameter values checked against the run's parameter table (tools/cli/parameters.hpp). The
// input is written to a manifest file in a fresh folder holding two scenario files, so globs
// resolve the same way on every run. Besides "no crash, no hang, no sanitizer report" it checks
// the contract: every rejection is a set of `FILE...` lines of bounded length, and an accepted
// manifest is within the documented limits.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "tools/cli/parameters.hpp"
#include "tools/sweep/manifest.hpp"

namespace {

using namespace bipednav;

constexpr std::size_t kMaxMessageLine = 1000;

// The folder of the manifest: made once per process, with worlds/a.yaml and worlds/b.yaml.
const std::filesystem::path& Folder() {
  static const std::filesystem::path folder = [] {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("bipednav_fuzz_manifest_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir / "worlds");
    std::ofstream(dir / "worlds" / "a.yaml") << "name: a\n";
    std::ofstream(dir / "worlds" / "b.yaml") << "name: b\n";
    return dir;
  }();
  return folder;
}

void CheckParameter(const std::string& key, const sim::yaml::Field& value, sim::yaml::Diagnostics& diag) {
  sim::RunOptions scratch;
  cli::ApplyParameter(key, value, diag, scratch);
}

void CheckAccepted(const sweep::SweepManifest& m) {
  FUZZ_CHECK(!m.name.empty(), "empty name accepted");
  FUZZ_CHECK(!m.scenarios.empty() && m.scenarios.size() <= sweep::kMaxScenarioSources, "scenarios");
  FUZZ_CHECK(m.seeds.size() <= sweep::kMaxSeeds, "seeds");
  std::size_t sets = 1;
  for (const sweep::ParameterAxis& axis : m.parameters) {
    FUZZ_CHECK(!axis.key.empty(), "empty parameter key");
    FUZZ_CHECK(!axis.values.empty() && axis.values.size() <= sweep::kMaxParameterValues, axis.key);
    sets *= axis.values.size();
    FUZZ_CHECK(sets <= sweep::kMaxParameterSets, "parameter grid over the limit");
  }
  for (const sweep::ScenarioSource& s : m.scenarios) {
    if (s.generated) {
      FUZZ_CHECK(s.generate.count >= 1 && s.generate.count <= sweep::kMaxGeneratedCount, "count");
      FUZZ_CHECK(!s.generate.difficulty_pct.empty() && s.generate.difficulty_pct.size() <= sweep::kMaxDifficulties,
                 "difficulties");
      for (int d : s.generate.difficulty_pct) FUZZ_CHECK(d >= 0 && d <= 100, "difficulty");
    } else {
      FUZZ_CHECK(!s.glob.pattern.empty() && s.glob.pattern.size() <= sweep::kMaxPatternChars, "pattern");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = Folder() / "m.yaml";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const auto manifest = sweep::LoadManifest(file.string(), CheckParameter);
  if (manifest) {
    CheckAccepted(*manifest);
  } else {
    FUZZ_CHECK(fuzz::LinesStartWith(manifest.error(), file.string(), kMaxMessageLine), manifest.error());
  }
  return 0;
}
