#include "tools/sweep/manifest.hpp"

#include <glob.h>

#include <algorithm>
#include <regex>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/scenario/yaml_reader.hpp"
#include "sim/worldgen/generator.hpp"

namespace bipednav::sweep {
namespace {

using sim::yaml::Describe;
using sim::yaml::Diagnostics;
using sim::yaml::Field;
using sim::yaml::MapView;

void ReadGlob(const Field& f, const std::filesystem::path& folder, Diagnostics& diag, ScenarioSource& out) {
  if (f.node.IsScalar()) {
    if (const auto p = sim::yaml::ReadString(f, diag)) out.glob.pattern = *p;
  } else {
    const MapView m(f, {"glob", "family"}, diag);
    if (!m.is_map()) return;
    const Field pattern = m.Require("glob");
    if (pattern.present()) {
      if (const auto p = sim::yaml::ReadString(pattern, diag)) out.glob.pattern = *p;
    }
    const Field family = m.Get("family");
    if (family.present()) {
      const auto name = sim::yaml::ReadString(family, diag);
      if (name && !std::regex_match(*name, std::regex("[a-z0-9_]+"))) {
        diag.Add(family.line, family.path, "must match [a-z0-9_]+, got '" + *name + "'");
      } else if (name) {
        out.glob.family = *name;
      }
    }
  }
  if (!out.glob.pattern.empty() && ExpandGlob(folder, out.glob.pattern).empty()) {
    diag.Add(f.line, f.path, "'" + out.glob.pattern + "' matches no file (relative to " + folder.string() + ")");
  }
}

void ReadGenerate(const MapView& m, Diagnostics& diag, ScenarioSource& out) {
  out.generated = true;
  const Field kind = m.Require("generate");
  if (kind.present()) {
    if (const auto name = sim::yaml::ReadString(kind, diag)) {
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
    const auto n = sim::yaml::ReadUnsigned(count, diag);
    if (n && (*n < 1 || *n > 100000)) {
      diag.Add(count.line, count.path, "must be in [1, 100000], got " + std::to_string(*n));
    } else if (n) {
      out.generate.count = static_cast<int>(*n);
    }
  }
  const Field seed = m.Get("seed");
  if (seed.present()) {
    if (const auto s = sim::yaml::ReadUnsigned(seed, diag)) out.generate.seed = *s;
  }
  const Field difficulty = m.Get("difficulty");
  if (!difficulty.present()) return;
  std::vector<Field> items;
  if (difficulty.node.IsSequence()) {
    items = sim::yaml::ReadList(difficulty, diag).value_or(std::vector<Field>{});
    if (items.empty()) diag.Add(difficulty.line, difficulty.path, "expected at least one difficulty");
  } else {
    items.push_back(difficulty);
  }
  out.generate.difficulty_pct.clear();
  for (const Field& item : items) {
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
  const auto items = sim::yaml::ReadList(f, diag);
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
  const auto items = sim::yaml::ReadList(f, diag);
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

/// A plain scalar as JSON: integer, number, true/false, or text (quoted scalars stay text).
nlohmann::json ScalarJson(const YAML::Node& n) {
  const std::string& text = n.Scalar();
  if (n.Tag() != "!") {
    if (std::regex_match(text, std::regex("-?[0-9]{1,15}"))) return std::stoll(text);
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
  std::set<std::string> seen;
  for (auto it = f.node.begin(); it != f.node.end(); ++it) {
    const int key_line = sim::yaml::LineOf(it->first);
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "";
    const std::string path = f.path + "." + key;
    if (key.rfind("nav.", 0) != 0 && key.rfind("sensors.", 0) != 0) {
      diag.Add(key_line, path, "expected a key under nav. or sensors. (`bipednav config` lists them)");
      continue;
    }
    if (!seen.insert(key).second) {
      diag.Add(key_line, path, "duplicate key");
      continue;
    }
    const Field values{it->second, path, sim::yaml::LineOf(it->second) > 0 ? sim::yaml::LineOf(it->second) : key_line};
    std::vector<Field> items;
    if (values.node.IsSequence()) {
      items = sim::yaml::ReadList(values, diag).value_or(std::vector<Field>{});
      if (items.empty()) diag.Add(values.line, values.path, "expected at least one value");
    } else {
      items.push_back(values);
    }
    ParameterAxis axis{key, {}};
    for (const Field& item : items) {
      if (!item.node.IsScalar()) {
        diag.Add(item.line, item.path, "expected a number, true/false or a word, got " + Describe(item.node));
        continue;
      }
      const nlohmann::json value = ScalarJson(item.node);
      const std::string problem = check(key, ParameterText(value));
      if (!problem.empty()) {
        diag.Add(item.line, item.path, problem);
      } else if (std::count(axis.values.begin(), axis.values.end(), value) > 0) {
        diag.Add(item.line, item.path, "repeats the value " + ParameterText(value));
      } else {
        axis.values.push_back(value);
      }
    }
    if (!axis.values.empty()) m.parameters.push_back(axis);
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
  YAML::Node root;
  try {
    if (std::filesystem::is_directory(path, ec)) return MakeError(path + ": cannot read the manifest: it is a folder");
    std::ifstream in(path);
    if (!in) return MakeError(path + ": cannot read the manifest: no such file or no permission");
    std::ostringstream text;
    text << in.rdbuf();
    m.text = text.str();
    root = YAML::Load(m.text);
  } catch (const YAML::Exception& e) {
    diag.Add(e.mark.is_null() ? 0 : e.mark.line + 1, "", "invalid YAML: " + e.msg);
    return MakeError(diag.Joined());
  }
  const MapView top(Field{root, "", 0}, {"name", "description", "scenarios", "seeds", "parameters"}, diag);
  if (!top.is_map()) return MakeError(diag.Joined());
  const Field name = top.Require("name");
  if (name.present()) {
    const auto n = sim::yaml::ReadString(name, diag);
    if (n && !std::regex_match(*n, std::regex("[a-z0-9_]+"))) {
      diag.Add(name.line, name.path, "must match [a-z0-9_]+, got '" + *n + "'");
    } else if (n) {
      m.name = *n;
    }
  }
  const Field description = top.Get("description");
  if (description.present()) m.description = sim::yaml::ReadString(description, diag).value_or("");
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
