#include "tools/sweep/manifest.hpp"

#include <glob.h>

#include <algorithm>
#include <cmath>

#include "sim/input/bounded_file.hpp"
#include "sim/input/bounded_yaml.hpp"
#include "sim/input/yaml_reader.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/worldgen/generator.hpp"

namespace bipednav::sweep {
namespace {

using sim::yaml::Describe;
using sim::yaml::Diagnostics;
using sim::yaml::Field;
using sim::yaml::MapView;
using sim::yaml::Quote;

/// A name-like value ([a-z0-9_]+, at most kMaxNameChars): the manifest's name, a family.
std::optional<std::string> ReadName(const Field& f, Diagnostics& diag) {
  // No std::regex here or below: GCC 12 warns inside it under the sanitizers (-Werror), and its
  // recursion overflows the stack on long text.
  const auto is_name_char = [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; };
  const auto name = sim::yaml::ReadString(f, sim::kMaxNameChars, diag);
  if (name && (name->empty() || !std::all_of(name->begin(), name->end(), is_name_char))) {
    diag.Add(f.line, f.path, "must match [a-z0-9_]+, got " + Quote(*name));
    return std::nullopt;
  }
  return name;
}

/// A list, or one value standing for a list of one; reports an empty list.
std::vector<Field> ReadOneOrList(const Field& f, std::size_t max_items, const std::string& what, Diagnostics& diag) {
  if (!f.node.IsSequence()) return {f};
  const std::vector<Field> items = sim::yaml::ReadList(f, max_items, diag).value_or(std::vector<Field>{});
  if (f.node.size() == 0) diag.Add(f.line, f.path, "expected at least one " + what);
  return items;
}

void ReadGlob(const Field& f, const std::filesystem::path& folder, Diagnostics& diag, ScenarioSource& out) {
  if (f.node.IsScalar()) {
    if (const auto p = sim::yaml::ReadString(f, kMaxPatternChars, diag)) out.glob.pattern = *p;
  } else {
    const MapView m(f, {"glob", "family"}, diag);
    if (!m.is_map()) return;
    const Field pattern = m.Require("glob");
    if (pattern.present()) {
      if (const auto p = sim::yaml::ReadString(pattern, kMaxPatternChars, diag)) out.glob.pattern = *p;
    }
    const Field family = m.Get("family");
    if (family.present()) out.glob.family = ReadName(family, diag).value_or("");
  }
  if (!out.glob.pattern.empty() && ExpandGlob(folder, out.glob.pattern).empty()) {
    diag.Add(f.line, f.path, Quote(out.glob.pattern) + " matches no file (relative to " + folder.string() + ")");
  }
}

void ReadGenerate(const MapView& m, Diagnostics& diag, ScenarioSource& out) {
  out.generated = true;
  const Field kind = m.Require("generate");
  if (kind.present()) {
    if (const auto name = sim::yaml::ReadString(kind, sim::kMaxNameChars, diag)) {
      auto family = sim::ParseWorldFamily(*name);
      if (family) {
        out.generate.family = *family;
      } else {
        diag.Add(kind.line, kind.path, family.error());
      }
    }
  }
  const Field count = m.Require("count");
  if (count.present()) {
    if (const auto n = sim::yaml::ReadInteger(count, 1, kMaxGeneratedCount, diag)) out.generate.count = static_cast<int>(*n);
  }
  const Field seed = m.Get("seed");
  if (seed.present()) {
    if (const auto s = sim::yaml::ReadUnsigned(seed, diag)) out.generate.seed = *s;
  }
  const Field difficulty = m.Get("difficulty");
  if (!difficulty.present()) return;
  out.generate.difficulty_pct.clear();
  for (const Field& item : ReadOneOrList(difficulty, kMaxDifficulties, "difficulty", diag)) {
    const auto d = sim::yaml::ReadNumber(item, diag);
    if (!d) continue;
    auto pct = sim::DifficultyPercent(*d);
    if (!pct) {
      diag.Add(item.line, item.path, pct.error());
    } else if (std::count(out.generate.difficulty_pct.begin(), out.generate.difficulty_pct.end(), *pct) > 0) {
      diag.Add(item.line, item.path, "repeats difficulty " + sim::yaml::FormatNumber(*d));
    } else {
      out.generate.difficulty_pct.push_back(*pct);
    }
  }
}

void ReadScenarios(const Field& f, const std::filesystem::path& folder, Diagnostics& diag, SweepManifest& m) {
  const auto items = sim::yaml::ReadList(f, kMaxScenarioSources, diag);
  if (!items) return;
  if (items->empty()) diag.Add(f.line, f.path, "expected at least one entry");
  for (const Field& item : *items) {
    ScenarioSource source;
    source.line = item.line;
    if (item.node.IsMap() && item.node["generate"]) {
      ReadGenerate(MapView(item, {"generate", "count", "seed", "difficulty"}, diag), diag, source);
    } else if (item.node.IsScalar() || item.node.IsMap()) {
      ReadGlob(item, folder, diag, source);
    } else {
      diag.Add(item.line, item.path, "expected a glob or {generate: KIND, count: N, ...}, got " + Describe(item.node));
      continue;
    }
    m.scenarios.push_back(source);
  }
}

void ReadSeeds(const Field& f, Diagnostics& diag, SweepManifest& m) {
  const auto items = sim::yaml::ReadList(f, kMaxSeeds, diag);
  if (!items) return;
  if (items->empty()) diag.Add(f.line, f.path, "expected at least one seed (or leave seeds out)");
  for (const Field& item : *items) {
    const auto seed = sim::yaml::ReadUnsigned(item, diag);
    if (!seed) continue;
    if (std::count(m.seeds.begin(), m.seeds.end(), *seed) > 0) {
      diag.Add(item.line, item.path, "repeats seed " + std::to_string(*seed));
    } else {
      m.seeds.push_back(*seed);
    }
  }
}

/// A scalar as JSON: integer, number, true/false, or text (quoted or !!str scalars stay text).
nlohmann::json ScalarJson(const YAML::Node& n) {
  const std::string& text = n.Scalar();
  if (n.Tag() != "!" && n.Tag() != std::string(sim::input::kCoreTagPrefix) + "str") {
    const std::size_t digits_from = !text.empty() && text[0] == '-' ? 1 : 0;
    const std::size_t digits = text.size() - digits_from;
    if (digits >= 1 && digits <= 15 &&
        std::all_of(text.begin() + static_cast<long>(digits_from), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return std::stoll(text);
    }
    double v = 0.0;
    if (YAML::convert<double>::decode(n, v) && std::isfinite(v)) return v;
    if (text == "true") return true;
    if (text == "false") return false;
  }
  return text;
}

void ReadParameters(const Field& f, Diagnostics& diag, const ParameterCheck& check, SweepManifest& m) {
  if (!f.node.IsMap()) {
    diag.Add(f.line, f.path, "expected a map of parameter keys to lists of values, got " + Describe(f.node));
    return;
  }
  std::size_t sets = 1;
  for (const auto& [key, values] : sim::yaml::ReadEntries(f, diag)) {
    if (key.rfind("nav.", 0) != 0 && key.rfind("sensors.", 0) != 0) {
      diag.Add(values.line, values.path, "expected a key under nav. or sensors. (`bipednav config` lists them)");
      continue;
    }
    ParameterAxis axis{key, {}};
    for (const Field& item : ReadOneOrList(values, kMaxParameterValues, "value", diag)) {
      if (!item.node.IsScalar()) {
        diag.Add(item.line, item.path, "expected a number, true/false or a word, got " + Describe(item.node));
        continue;
      }
      const std::size_t problems = diag.size();
      check(key, item, diag);
      if (diag.size() > problems) continue;
      const nlohmann::json value = ScalarJson(item.node);
      if (std::count(axis.values.begin(), axis.values.end(), value) > 0) {
        diag.Add(item.line, item.path, "repeats the value " + ParameterText(value));
      } else {
        axis.values.push_back(value);
      }
    }
    if (axis.values.empty()) continue;
    sets *= axis.values.size();
    if (sets > kMaxParameterSets) {
      diag.Add(values.line, values.path,
               "the grid would have more than " + std::to_string(kMaxParameterSets) + " parameter sets");
      return;
    }
    m.parameters.push_back(axis);
  }
}

}  // namespace

std::vector<std::string> ExpandGlob(const std::filesystem::path& folder, const std::string& pattern) {
  const std::filesystem::path full =
      std::filesystem::path(pattern).is_absolute() ? std::filesystem::path(pattern) : folder / pattern;
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(full.c_str(), 0, nullptr, &g) == 0) {
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  }
  ::globfree(&g);
  return out;
}

std::string ParameterText(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

Result<SweepManifest> LoadManifest(const std::string& path, const ParameterCheck& check) {
  Diagnostics diag(path);
  std::error_code ec;
  SweepManifest m;
  m.file = std::filesystem::absolute(path, ec);
  m.folder = m.file.parent_path();
  auto text = sim::input::ReadRegularFile(path, kMaxManifestFileBytes, "manifest");
  if (!text) return MakeError(text.error());
  m.text = *text;
  auto root = sim::input::LoadBoundedYaml(m.text, path);
  if (!root) return MakeError(root.error());
  const MapView top(Field{*root, "", 0}, {"name", "description", "scenarios", "seeds", "parameters"}, diag);
  if (!top.is_map()) return MakeError(diag.Joined());
  const Field name = top.Require("name");
  if (name.present()) m.name = ReadName(name, diag).value_or("");
  const Field description = top.Get("description");
  if (description.present()) {
    m.description = sim::yaml::ReadString(description, sim::kMaxDescriptionChars, diag).value_or("");
  }
  const Field scenarios = top.Require("scenarios");
  if (scenarios.present()) ReadScenarios(scenarios, m.folder, diag, m);
  const Field seeds = top.Get("seeds");
  if (seeds.present()) ReadSeeds(seeds, diag, m);
  const Field parameters = top.Get("parameters");
  if (parameters.present() && !parameters.node.IsNull()) ReadParameters(parameters, diag, check, m);
  if (!diag.empty()) return MakeError(diag.Joined());
  return m;
}

}  // namespace bipednav::sweep
