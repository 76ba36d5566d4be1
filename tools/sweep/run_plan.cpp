#include "tools/sweep/run_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "sim/scenario/scenario_loader.hpp"
#include "sim/worldgen/generator.hpp"
#include "tools/os/atomic_file.hpp"

namespace bipednav::sweep {
namespace {

namespace fs = std::filesystem;

std::string Recorded(const fs::path& file, const fs::path& out_dir) {
  const fs::path rel = file.lexically_relative(out_dir);
  if (!rel.empty() && *rel.begin() != "..") return rel.string();
  return file.string();
}

/// True when text[from, to) is `min_count` or more decimal digits (and at most `max_count`).
bool DigitsAt(const std::string& text, std::size_t from, std::size_t to, std::size_t min_count, std::size_t max_count) {
  if (to < from || to > text.size() || to - from < min_count || to - from > max_count) return false;
  return std::all_of(text.begin() + static_cast<long>(from), text.begin() + static_cast<long>(to),
                     [](char c) { return c >= '0' && c <= '9'; });
}

/// Family and difficulty from a generated world's name, if it has the generator's form
/// KIND_dDDD_sS_III (KIND a family, DDD three digits, S digits, III three or more digits).
bool FromGeneratedName(const std::string& name, ScenarioEntry& e) {
  for (const char* kind : {"forest", "rooms", "pedestrians", "open"}) {
    const std::string prefix = std::string(kind) + "_d";
    if (name.rfind(prefix, 0) != 0) continue;
    const std::size_t d = prefix.size();
    const std::size_t s = name.find("_s", d);
    const std::size_t i = s == std::string::npos ? s : name.find('_', s + 2);
    if (s != d + 3 || !DigitsAt(name, d, s, 3, 3) || i == std::string::npos || !DigitsAt(name, s + 2, i, 1, 20) ||
        !DigitsAt(name, i + 1, name.size(), 3, 20)) {
      return false;
    }
    e.family = kind;
    e.difficulty_pct = std::stoi(name.substr(d, 3));
    return true;
  }
  return false;
}

Result<bool> WriteIfChanged(const std::string& path, const std::string& text) {
  auto existing = os::ReadFile(path);
  if (existing && *existing == text) return true;
  return os::WriteFileAtomically(path, text);
}

Result<bool> AddGenerated(const GenerateSource& g, const fs::path& out_dir, std::vector<ScenarioEntry>& out) {
  for (int pct : g.difficulty_pct) {
    for (int i = 0; i < g.count; ++i) {
      auto world = sim::GenerateWorld(sim::GenerateRequest{g.family, pct, g.seed, i});
      if (!world) return MakeError(world.error());
      const fs::path file = out_dir / "scenarios" / sim::ToString(g.family) / (world->name + ".yaml");
      if (auto written = WriteIfChanged(file.string(), world->yaml); !written) return MakeError(written.error());
      auto scenario = sim::ParseScenario(world->yaml, file.string());
      if (!scenario) return MakeError(scenario.error());
      ScenarioEntry e{file.string(), Recorded(file, out_dir), sim::ToString(g.family), pct, std::move(*scenario)};
      out.push_back(std::move(e));
    }
  }
  return true;
}

std::vector<ParameterSet> Grid(const std::vector<ParameterAxis>& axes) {
  std::vector<nlohmann::json> sets{nlohmann::json::object()};
  for (const ParameterAxis& axis : axes) {
    std::vector<nlohmann::json> next;
    for (const nlohmann::json& partial : sets) {
      for (const nlohmann::json& value : axis.values) {
        nlohmann::json extended = partial;
        extended[axis.key] = value;
        next.push_back(extended);
      }
    }
    sets = next;
  }
  std::vector<ParameterSet> out;
  for (const nlohmann::json& values : sets) out.push_back(ParameterSet{values, ParametersHash(values)});
  return out;
}

}  // namespace

std::string ParametersHash(const nlohmann::json& values) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : values.dump()) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

std::string RunKey(const std::string& scenario_file, std::uint64_t seed, const std::string& parameters_hash) {
  return scenario_file + "\n" + std::to_string(seed) + "\n" + parameters_hash;
}

Result<SweepPlan> PlanSweep(const SweepManifest& manifest, const fs::path& out_dir_in) {
  const fs::path out_dir = fs::absolute(out_dir_in).lexically_normal();
  SweepPlan plan;
  std::set<std::string> seen_files;
  std::map<std::string, std::string> names;  // scenario name -> file
  std::string errors;
  for (const ScenarioSource& source : manifest.scenarios) {
    std::vector<ScenarioEntry> entries;
    if (source.generated) {
      if (auto added = AddGenerated(source.generate, out_dir, entries); !added) return MakeError(added.error());
    } else {
      for (const std::string& file : ExpandGlob(manifest.folder, source.glob.pattern)) {
        const fs::path path = fs::absolute(file).lexically_normal();
        auto scenario = sim::LoadScenario(path.string());
        if (!scenario) {
          errors += (errors.empty() ? "" : "\n") + scenario.error();
          continue;
        }
        ScenarioEntry e{path.string(), Recorded(path, out_dir), source.glob.family, std::nullopt, std::move(*scenario)};
        if (e.family.empty() && !FromGeneratedName(e.scenario.name, e)) e.family = path.parent_path().filename().string();
        entries.push_back(std::move(e));
      }
    }
    for (ScenarioEntry& e : entries) {
      if (!seen_files.insert(e.path).second) continue;  // matched by an earlier entry
      auto [it, fresh] = names.emplace(e.scenario.name, e.path);
      if (!fresh) {
        errors += (errors.empty() ? "" : "\n") + manifest.file.string() + ":" + std::to_string(source.line) +
                  ": scenarios: two scenario files are named '" + e.scenario.name + "' (" + it->second + ", " + e.path +
                  "): results are paired by scenario name";
        continue;
      }
      plan.scenarios.push_back(std::move(e));
    }
  }
  if (!errors.empty()) return MakeError(errors);
  plan.parameter_sets = Grid(manifest.parameters);
  for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
    const std::vector<std::uint64_t> seeds =
        manifest.seeds.empty() ? std::vector<std::uint64_t>{plan.scenarios[s].scenario.seed} : manifest.seeds;
    for (std::size_t p = 0; p < plan.parameter_sets.size(); ++p) {
      for (std::uint64_t seed : seeds) {
        PlannedRun run;
        run.index = plan.runs.size();
        run.scenario = s;
        run.parameter_set = p;
        run.seed = seed;
        run.id = plan.scenarios[s].scenario.name + "-s" + std::to_string(seed) + "-p" +
                 plan.parameter_sets[p].hash.substr(0, 8);
        plan.runs.push_back(run);
      }
    }
  }
  return plan;
}

Result<std::pair<int, int>> ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos || !DigitsAt(text, 0, slash, 1, 6) || !DigitsAt(text, slash + 1, text.size(), 1, 6)) {
    return MakeError("expected I/N (e.g. 3/8), got '" + text + "'");
  }
  const int i = std::stoi(text.substr(0, slash)), n = std::stoi(text.substr(slash + 1));
  if (n < 1 || i < 1 || i > n) return MakeError("needs 1 <= I <= N, got '" + text + "'");
  return std::make_pair(i, n);
}

std::vector<PlannedRun> ShardRuns(const std::vector<PlannedRun>& runs, int shard, int shards) {
  std::vector<PlannedRun> out;
  for (std::size_t k = static_cast<std::size_t>(shard - 1); k < runs.size(); k += static_cast<std::size_t>(shards)) {
    out.push_back(runs[k]);
  }
  return out;
}

}  // namespace bipednav::sweep
