#include "sim/input/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/input/bounded_yaml.hpp"
#include "sim/input/printable.hpp"

namespace bipednav::sim::yaml {
namespace {

bool IsCore(const std::string& tag, const char* name) { return tag == std::string(input::kCoreTagPrefix) + name; }

bool Untagged(const YAML::Node& n) { return n.Tag() == "?" || n.Tag().empty(); }

/// True when the scalar's tag allows text (untagged, quoted or !!str).
bool TextTag(const YAML::Node& n) { return Untagged(n) || n.Tag() == "!" || IsCore(n.Tag(), "str"); }

std::string Range(double lo, double hi, const std::string& unit, bool open_low) {
  return std::string(open_low ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) + "]" +
         (unit.empty() ? "" : " " + unit);
}

/// Digits with an optional leading '-' or '+'; false for anything else.
bool IsDecimalInteger(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
  }
  return true;
}

}  // namespace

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

std::string Shorten(const std::string& text) { return input::Printable(text, kQuoteChars); }

std::string Quote(const std::string& text) {
  const std::string note = text.size() <= kQuoteChars ? "" : " (" + std::to_string(text.size()) + " characters)";
  return "'" + Shorten(text) + "'" + note;
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size());
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!") return "the string " + Quote(node.Scalar());
      if (!Untagged(node)) return Quote(node.Scalar()) + " tagged " + input::TagName(node.Tag());
      return Quote(node.Scalar());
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
      diag_.Add(key_line, Child(Shorten(key)), "unknown key (allowed here: " + list + ")");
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

std::vector<std::pair<std::string, Field>> ReadEntries(const Field& field, Diagnostics& diag) {
  std::vector<std::pair<std::string, Field>> out;
  if (!field.node.IsMap()) {
    diag.Add(field.line, field.path, "expected a map, got " + Describe(field.node));
    return out;
  }
  for (auto it = field.node.begin(); it != field.node.end(); ++it) {
    const int key_line = LineOf(it->first);
    if (!it->first.IsScalar()) {
      diag.Add(key_line, field.path, "keys must be plain names, got " + Describe(it->first));
      continue;
    }
    const std::string key = it->first.Scalar();
    const std::string path = field.path.empty() ? Shorten(key) : field.path + "." + Shorten(key);
    const bool seen = std::any_of(out.begin(), out.end(), [&](const auto& e) { return e.first == key; });
    if (seen) {
      diag.Add(key_line, path, "duplicate key");
      continue;
    }
    const YAML::Node value = it->second;  // a copy: the iterator's pair is a temporary
    const bool has_own_line = value.IsScalar() || value.IsSequence() || value.IsMap();
    out.emplace_back(key, Field{value, path, has_own_line ? LineOf(value) : key_line});
  }
  return out;
}

std::optional<std::vector<Field>> ReadList(const Field& field, std::size_t max_items, Diagnostics& diag) {
  if (!field.node.IsSequence()) {
    diag.Add(field.line, field.path, "expected a list, got " + Describe(field.node));
    return std::nullopt;
  }
  if (field.node.size() > max_items) {
    diag.Add(field.line, field.path,
             "at most " + std::to_string(max_items) + " entries, got " + std::to_string(field.node.size()));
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
  // A quoted scalar is a string even if it looks like a number; a tag must say int or float.
  if (!Untagged(n) && !IsCore(n.Tag(), "int") && !IsCore(n.Tag(), "float")) {
    diag.Add(field.line, field.path, "expected a number, got " + Describe(n));
    return std::nullopt;
  }
  double value = 0.0;
  if (!YAML::convert<double>::decode(n, value)) {
    diag.Add(field.line, field.path, "expected a number, got " + Describe(n));
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    diag.Add(field.line, field.path, "must be a finite number, got " + Shorten(n.Scalar()));
    return std::nullopt;
  }
  return value;
}

std::optional<double> ReadNumberIn(const Field& field, double lo, double hi, const std::string& unit,
                                   Diagnostics& diag) {
  const auto v = ReadNumber(field, diag);
  if (v && !(*v >= lo && *v <= hi)) {
    diag.Add(field.line, field.path, "must be in " + Range(lo, hi, unit, false) + ", got " + FormatNumber(*v));
    return std::nullopt;
  }
  return v;
}

std::optional<std::vector<double>> ReadNumbers(const Field& field, std::size_t count, double bound,
                                               const std::string& unit, Diagnostics& diag) {
  if (!field.node.IsSequence() || field.node.size() != count) {
    diag.Add(field.line, field.path,
             "expected a list of " + std::to_string(count) + " numbers, got " + Describe(field.node));
    return std::nullopt;
  }
  const auto items = ReadList(field, count, diag);
  std::vector<double> out;
  bool ok = true;
  for (const Field& item : *items) {
    const auto v = ReadNumberIn(item, -bound, bound, unit, diag);
    ok = ok && v.has_value();
    out.push_back(v.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

namespace {

/// A number above 0 (`open` true: > 0, else >= 0) and at most `hi`.
std::optional<double> ReadFromZero(const Field& field, bool open, double hi, const std::string& unit, Diagnostics& diag) {
  const auto v = ReadNumber(field, diag);
  if (!v) return v;
  if (open ? *v <= 0.0 : *v < 0.0) {
    diag.Add(field.line, field.path, std::string(open ? "must be > 0" : "must be >= 0") + ", got " + FormatNumber(*v));
    return std::nullopt;
  }
  if (*v > hi) {
    diag.Add(field.line, field.path, "must be in " + Range(0.0, hi, unit, open) + ", got " + FormatNumber(*v));
    return std::nullopt;
  }
  return v;
}

}  // namespace

std::optional<double> ReadPositive(const Field& field, double hi, const std::string& unit, Diagnostics& diag) {
  return ReadFromZero(field, true, hi, unit, diag);
}

std::optional<double> ReadNonNegative(const Field& field, double hi, const std::string& unit, Diagnostics& diag) {
  return ReadFromZero(field, false, hi, unit, diag);
}

std::optional<std::int64_t> ReadInteger(const Field& field, std::int64_t lo, std::int64_t hi, Diagnostics& diag) {
  const YAML::Node& n = field.node;
  const bool tag_ok = n.IsScalar() && (Untagged(n) || IsCore(n.Tag(), "int"));
  // 18 digits always fit in 64 bits; a longer number is out of any range we accept.
  if (!tag_ok || !IsDecimalInteger(n.Scalar()) || n.Scalar().size() > 19) {
    diag.Add(field.line, field.path, "expected an integer, got " + Describe(n));
    return std::nullopt;
  }
  const std::int64_t v = std::stoll(n.Scalar());
  if (v < lo || v > hi) {
    diag.Add(field.line, field.path,
             "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
    return std::nullopt;
  }
  return v;
}

std::optional<std::uint64_t> ReadUnsigned(const Field& field, Diagnostics& diag) {
  const YAML::Node& n = field.node;
  const bool tag_ok = n.IsScalar() && (Untagged(n) || IsCore(n.Tag(), "int"));
  const std::string s = tag_ok ? n.Scalar() : "";
  const bool digits = IsDecimalInteger(s) && s[0] != '-' && s[0] != '+';
  // 2^64 - 1 = 18446744073709551615 has 20 digits.
  const bool fits = digits && (s.size() < 20 || (s.size() == 20 && s <= "18446744073709551615"));
  if (!fits) {
    diag.Add(field.line, field.path, "expected a non-negative integer, got " + Describe(n));
    return std::nullopt;
  }
  return std::stoull(s);
}

std::optional<bool> ReadBool(const Field& field, Diagnostics& diag) {
  const YAML::Node& n = field.node;
  bool value = false;
  const bool tag_ok = n.IsScalar() && (Untagged(n) || IsCore(n.Tag(), "bool"));
  if (!tag_ok || !YAML::convert<bool>::decode(n, value)) {
    diag.Add(field.line, field.path, "expected true or false, got " + Describe(n));
    return std::nullopt;
  }
  return value;
}

std::optional<std::string> ReadString(const Field& field, std::size_t max_chars, Diagnostics& diag) {
  if (!field.node.IsScalar()) {
    diag.Add(field.line, field.path, "expected text, got " + Describe(field.node));
    return std::nullopt;
  }
  if (!TextTag(field.node)) {
    diag.Add(field.line, field.path, "expected text, got " + Describe(field.node));
    return std::nullopt;
  }
  if (field.node.Scalar().size() > max_chars) {
    diag.Add(field.line, field.path,
             "at most " + std::to_string(max_chars) + " characters, got " + std::to_string(field.node.Scalar().size()));
    return std::nullopt;
  }
  return field.node.Scalar();
}

std::optional<std::size_t> ReadChoice(const Field& field, const std::vector<std::string>& choices,
                                      Diagnostics& diag) {
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : " | ") + c;
  if (field.node.IsScalar() && TextTag(field.node)) {
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (field.node.Scalar() == choices[i]) return i;
    }
  }
  diag.Add(field.line, field.path, "must be one of " + list + ", got " + Describe(field.node));
  return std::nullopt;
}

}  // namespace bipednav::sim::yaml
