#include "tools/cli/parameters.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <sstream>
#include <vector>

#include "nav/navigator/navigator_parameters.hpp"
#include "sim/core/sensor_parameters.hpp"
#include "sim/input/bounded_yaml.hpp"
#include "sim/input/yaml_reader.hpp"

namespace bipednav::cli {
namespace {

using sim::yaml::Diagnostics;
using sim::yaml::Field;

// One registry entry: a parameter of the navigator's or the sensor suite's table
// (nav/navigator/navigator_parameters.hpp, sim/core/sensor_parameters.hpp) under its section.
struct RegistryEntry {
  std::string key;  // "nav.max_vel_x"
  std::string description;
  std::function<std::string(const sim::RunOptions&)> get;
  /// Reads the value into the options; problems go to `diag` (naming the key and line).
  std::function<void(const Field&, Diagnostics&, sim::RunOptions&)> set;
};

/// Reads `f` as the kind and range of `p` (the strict readers name the key and line).
template <class C>
std::optional<double> ReadValue(const Parameter<C>& p, const Field& f, Diagnostics& diag) {
  switch (p.kind) {
    case ParameterKind::kNumber: return sim::yaml::ReadNumberIn(f, p.lo, p.hi, "", diag);
    case ParameterKind::kInteger: {
      const auto v = sim::yaml::ReadInteger(f, static_cast<std::int64_t>(p.lo), static_cast<std::int64_t>(p.hi), diag);
      if (v) return static_cast<double>(*v);
      return std::nullopt;
    }
    case ParameterKind::kFlag: {
      const auto v = sim::yaml::ReadBool(f, diag);
      if (v) return *v ? 1.0 : 0.0;
      return std::nullopt;
    }
    case ParameterKind::kChoice: {
      const auto i = sim::yaml::ReadChoice(f, p.choices, diag);
      if (i) return static_cast<double>(*i);
      return std::nullopt;
    }
  }
  return std::nullopt;
}

template <class C, class Section>
void AddSection(const char* prefix, const std::vector<Parameter<C>>& table, Section section,
                std::vector<RegistryEntry>& out) {
  for (const Parameter<C>& p : table) {
    out.push_back(RegistryEntry{
        std::string(prefix) + "." + p.key, p.Describe(),
        [&p, section](const sim::RunOptions& o) { return p.Format(section(const_cast<sim::RunOptions&>(o))); },
        [&p, section](const Field& f, Diagnostics& diag, sim::RunOptions& o) {
          if (const auto v = ReadValue(p, f, diag)) p.set(section(o), *v);
        }});
  }
}

const std::vector<RegistryEntry>& Registry() {
  static const std::vector<RegistryEntry> kEntries = [] {
    std::vector<RegistryEntry> all;
    AddSection("nav", nav::NavigatorParameters(), [](sim::RunOptions& o) -> auto& { return o.nav; }, all);
    AddSection("sensors", sim::SensorParameters(), [](sim::RunOptions& o) -> auto& { return o.simulation.sensors; }, all);
    return all;
  }();
  return kEntries;
}

/// True when some parameter's key starts with `prefix.` (a section such as "sensors.lidar").
bool IsSection(const std::string& prefix) {
  const auto& all = Registry();
  return std::any_of(all.begin(), all.end(), [&](const RegistryEntry& p) {
    return p.key.rfind(prefix + ".", 0) == 0;
  });
}

/// Sets the parameter `key` from `value`; an unknown key is reported at the value.
void SetParameter(const std::string& key, const Field& value, Diagnostics& diag, sim::RunOptions& o) {
  const auto& all = Registry();
  const auto found = std::find_if(all.begin(), all.end(), [&](const RegistryEntry& p) { return key == p.key; });
  if (found == all.end()) {
    diag.Add(value.line, value.path,
             IsSection(key) ? "expected a map of parameters, got " + sim::yaml::Describe(value.node)
                            : "unknown parameter (bipednav config lists them)");
    return;
  }
  found->set(value, diag, o);
}

/// Applies every leaf of a section map; nested maps extend the key ("sensors.lidar.rate_hz").
/// Depth is bounded by the YAML limits the scenario was loaded under.
void ApplySection(const Field& section, Diagnostics& diag, sim::RunOptions& o) {
  for (const auto& entry : sim::yaml::ReadEntries(section, diag)) {
    const Field& field = entry.second;
    if (field.node.IsMap() && IsSection(field.path)) {
      ApplySection(field, diag, o);
      continue;
    }
    SetParameter(field.path, field, diag, o);
  }
}

}  // namespace

void ApplyParameter(const std::string& key, const Field& value, Diagnostics& diag, sim::RunOptions& options) {
  SetParameter(key, value, diag, options);
}

Result<bool> ApplySetOptions(const std::vector<std::string>& sets, sim::RunOptions& options) {
  Diagnostics diag("--set");
  for (const std::string& item : sets) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      diag.Add(0, "", "expected KEY=VALUE, e.g. --set nav.max_vel_x=0.4, got " + sim::yaml::Quote(item));
      continue;
    }
    const std::string key = item.substr(0, eq);
    // The value is YAML text from the user: loaded under the same limits as a scenario file.
    auto value = sim::input::LoadBoundedYaml(item.substr(eq + 1), "--set " + sim::yaml::Shorten(key));
    if (!value) {
      diag.AddRaw(value.error());
      continue;
    }
    const Field field{*value, sim::yaml::Shorten(key), 0};
    if (!value->IsScalar()) {
      diag.Add(0, field.path, "expected one number, word or true/false, got " + sim::yaml::Describe(*value));
      continue;
    }
    ApplyParameter(key, field, diag, options);
  }
  if (diag.empty()) return true;
  return MakeError(diag.Joined());
}

Result<bool> ApplyParameterOverrides(const YAML::Node& nav, const YAML::Node& sensors, const std::string& source,
                                     sim::RunOptions& options) {
  Diagnostics diag(source);
  for (const auto& [name, node] : {std::pair<const char*, const YAML::Node&>{"nav", nav}, {"sensors", sensors}}) {
    if (node && node.IsMap()) ApplySection(Field{node, name, sim::yaml::LineOf(node)}, diag, options);
  }
  if (diag.empty()) return true;
  return MakeError(diag.Joined());
}

std::string FormatParameters(const sim::RunOptions& options) {
  std::ostringstream out;
  std::string section;
  std::string subsection;
  for (const RegistryEntry& p : Registry()) {
    const std::string key = p.key;
    const std::size_t dot = key.find('.');
    const std::string top = key.substr(0, dot);
    std::string rest = key.substr(dot + 1);
    if (top != section) {
      out << top << ":\n";
      section = top;
      subsection.clear();
    }
    std::string indent = "  ";
    const std::size_t dot2 = rest.find('.');
    if (dot2 != std::string::npos) {
      const std::string sub = rest.substr(0, dot2);
      if (sub != subsection) {
        out << "  " << sub << ":\n";
        subsection = sub;
      }
      rest = rest.substr(dot2 + 1);
      indent = "    ";
    }
    out << indent << rest << ": " << p.get(options) << "  # " << p.description << "\n";
  }
  return out.str();
}

}  // namespace bipednav::cli
