#include "sim/scenario/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

namespace bipednav::sim::yaml {

void Diagnostics::Add(int line, const std::string& path, const std::string& what) {
  std::ostringstream s;
  s << source_;
  if (line > 0) s << ':' << line;
  s << ": ";
  if (!path.empty()) s << path << ": ";
  s << what;
  messages_.push_back(s.str());
}

std::string Diagnostics::Joined() const {
  std::string out;
  for (const std::string& m : messages_) {
    if (!out.empty()) out += '\n';
    out += m;
  }
  return out;
}

int LineOf(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size());
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    default:
      return "nothing (null)";
  }
}

std::string FormatNumber(double value) {
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

MapView::MapView(const Field& field, const std::vector<std::string>& allowed, Diagnostics& diag)
    : diag_(diag), path_(field.path), line_(field.line) {
  if (!field.node.IsMap()) {
    diag_.Add(field.line, path_, "expected a map, got " + Describe(field.node));
    return;
  }
  is_map_ = true;
  for (auto it = field.node.begin(); it != field.node.end(); ++it) {
    const int key_line = LineOf(it->first);
    if (!it->first.IsScalar()) {
      diag_.Add(key_line, path_, "keys must be plain names, got " + Describe(it->first));
      continue;
    }
    const std::string key = it->first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      diag_.Add(key_line, Child(key), "unknown key (allowed here: " + list + ")");
      continue;
    }
    if (Has(key)) {
      diag_.Add(key_line, Child(key), "duplicate key");
      continue;
    }
    entries_.push_back(Entry{key, it->second, key_line});
  }
}

std::string MapView::Child(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool MapView::Has(const std::string& key) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const Entry& e) { return e.key == key; });
}

Field MapView::Get(const std::string& key) const {
  for (const Entry& e : entries_) {
    if (e.key != key) continue;
    const bool has_own_line = e.value.IsScalar() || e.value.IsSequence() || e.value.IsMap();
    return Field{e.value, Child(key), has_own_line ? LineOf(e.value) : e.key_line};
  }
  return Field{YAML::Node(YAML::NodeType::Undefined), Child(key), line_};
}

Field MapView::Require(const std::string& key) const {
  Field f = Get(key);
  // A missing top-level key has no useful line (the document's first line would mislead).
  if (!f.present() && is_map_) diag_.Add(path_.empty() ? 0 : line_, f.path, "required key missing");
  return f;
}

std::optional<std::vector<Field>> ReadList(const Field& field, Diagnostics& diag) {
  if (!field.node.IsSequence()) {
    diag.Add(field.line, field.path, "expected a list, got " + Describe(field.node));
    return std::nullopt;
  }
  std::vector<Field> out;
  for (std::size_t i = 0; i < field.node.size(); ++i) {
    const YAML::Node child = field.node[i];
    const int line = LineOf(child);
    out.push_back(Field{child, field.path + "[" + std::to_string(i) + "]",
                        line > 0 ? line : field.line});
  }
  return out;
}

std::optional<double> ReadNumber(const Field& field, Diagnostics& diag) {
  const YAML::Node& n = field.node;
  if (!n.IsScalar()) {
    diag.Add(field.line, field.path, "expected a number, got " + Describe(n));
    return std::nullopt;
  }
  if (n.Tag() == "!") {  // a quoted scalar is a string, even if it looks like a number
    diag.Add(field.line, field.path, "expected a number, got the string \"" + n.Scalar() + "\"");
    return std::nullopt;
  }
  double value = 0.0;
  if (!YAML::convert<double>::decode(n, value)) {
    diag.Add(field.line, field.path, "expected a number, got " + Describe(n));
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    diag.Add(field.line, field.path, "must be a finite number, got " + n.Scalar());
    return std::nullopt;
  }
  return value;
}

std::optional<std::vector<double>> ReadNumbers(const Field& field, std::size_t count,
                                               Diagnostics& diag) {
  if (!field.node.IsSequence()) {
    diag.Add(field.line, field.path,
             "expected a list of " + std::to_string(count) + " numbers, got " +
                 Describe(field.node));
    return std::nullopt;
  }
  if (field.node.size() != count) {
    diag.Add(field.line, field.path,
             "expected a list of " + std::to_string(count) + " numbers, got " +
                 Describe(field.node));
    return std::nullopt;
  }
  const auto items = ReadList(field, diag);
  std::vector<double> out;
  bool ok = true;
  for (const Field& item : *items) {
    const auto v = ReadNumber(item, diag);
    ok = ok && v.has_value();
    out.push_back(v.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::uint64_t> ReadUnsigned(const Field& field, Diagnostics& diag) {
  static const std::regex kDigits("[0-9]{1,19}");
  if (!field.node.IsScalar() || field.node.Tag() == "!" || !std::regex_match(field.node.Scalar(), kDigits)) {
    diag.Add(field.line, field.path, "expected a non-negative integer, got " + Describe(field.node));
    return std::nullopt;
  }
  return std::stoull(field.node.Scalar());
}

std::optional<std::string> ReadString(const Field& field, Diagnostics& diag) {
  if (!field.node.IsScalar()) {
    diag.Add(field.line, field.path, "expected text, got " + Describe(field.node));
    return std::nullopt;
  }
  return field.node.Scalar();
}

std::optional<double> ReadPositive(const Field& field, Diagnostics& diag) {
  const auto v = ReadNumber(field, diag);
  if (v && *v <= 0.0) {
    diag.Add(field.line, field.path, "must be > 0, got " + FormatNumber(*v));
    return std::nullopt;
  }
  return v;
}

std::optional<double> ReadNonNegative(const Field& field, Diagnostics& diag) {
  const auto v = ReadNumber(field, diag);
  if (v && *v < 0.0) {
    diag.Add(field.line, field.path, "must be >= 0, got " + FormatNumber(*v));
    return std::nullopt;
  }
  return v;
}

std::optional<std::size_t> ReadChoice(const Field& field, const std::vector<std::string>& choices,
                                      Diagnostics& diag) {
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : " | ") + c;
  if (field.node.IsScalar()) {
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (field.node.Scalar() == choices[i]) return i;
    }
  }
  diag.Add(field.line, field.path, "must be one of " + list + ", got " + Describe(field.node));
  return std::nullopt;
}

}  // namespace bipednav::sim::yaml
