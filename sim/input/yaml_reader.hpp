// Strict reading of YAML nodes into values, for every YAML file a user gives bipednav (scenarios,
// their nav:/sensors: overrides): every problem is collected as one message
// `FILE:LINE: KEY.PATH: what is wrong` (LINE is 1-based and omitted when yaml-cpp has no mark).
// Load the node tree with LoadBoundedYaml() (bounded_yaml.hpp) first.
//
// Tags: a number may be untagged (plain) or tagged !!int / !!float; text may be plain, quoted or
// !!str; a boolean plain or !!bool. Any other tag contradicts the expected type and is refused
// (`duration: !!str 90` is not a number), as is a quoted number. Values quoted in messages are
// shortened to kQuoteChars characters.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bipednav::sim::yaml {

/// Longest value quoted whole in a message; longer ones are cut and their length given.
inline constexpr std::size_t kQuoteChars = 60;

/// The collected error messages for one source file.
class Diagnostics {
 public:
  explicit Diagnostics(std::string source) : source_(std::move(source)) {}

  /// Records `source:line: path: what` (`line` <= 0: no line; empty path: no path part).
  void Add(int line, const std::string& path, const std::string& what);
  /// Records a message that is already complete (e.g. from LoadBoundedYaml).
  void AddRaw(const std::string& message) { messages_.push_back(message); }
  bool empty() const { return messages_.empty(); }
  std::size_t size() const { return messages_.size(); }
  const std::vector<std::string>& messages() const { return messages_; }
  const std::string& source() const { return source_; }
  /// All messages, one per line.
  std::string Joined() const;

 private:
  std::string source_;
  std::vector<std::string> messages_;
};

/// 1-based line of a node, or 0 if yaml-cpp has no mark for it.
int LineOf(const YAML::Node& node);

/// One value with where it came from.
struct Field {
  YAML::Node node;   // undefined when the key is absent
  std::string path;  // e.g. "world.obstacles[2].radius"
  int line = 0;      // 1-based; the key's line for null values and absent keys the map's line
  bool present() const { return node.IsDefined(); }
};

/// A short description of a node's kind for messages: "a list of 3", "a map", "nothing (null)",
/// or the scalar quoted (shortened to kQuoteChars): 'fast', the string '1.0' (quoted in the file),
/// '90' tagged !!str.
std::string Describe(const YAML::Node& node);

/// `text` cut to kQuoteChars characters ("..." appended when cut), control characters escaped.
std::string Shorten(const std::string& text);

/// `text` quoted for a message, shortened to kQuoteChars: 'abc' or 'abcd...' (30000 characters).
std::string Quote(const std::string& text);

/// Formats a number for messages (shortest round-trip-ish form, e.g. -0.1, 1e+09).
std::string FormatNumber(double value);

/// A YAML map read under a fixed set of allowed keys. Construction reports a node that is not a
/// map, every key that is not allowed ("unknown key") and every duplicated key.
class MapView {
 public:
  MapView(const Field& field, const std::vector<std::string>& allowed, Diagnostics& diag);

  bool is_map() const { return is_map_; }
  bool Has(const std::string& key) const;
  /// The child field; absent keys give an undefined node (with the map's line).
  Field Get(const std::string& key) const;
  /// As Get(), but reports "required key missing" when absent (with the map's line, or no line
  /// for the top level).
  Field Require(const std::string& key) const;
  const std::string& path() const { return path_; }
  int line() const { return line_; }

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    int key_line = 0;
  };
  std::string Child(const std::string& key) const;

  Diagnostics& diag_;
  std::string path_;
  int line_ = 0;
  bool is_map_ = false;
  std::vector<Entry> entries_;
};

/// The entries of a map whose keys are not fixed (parameter sections): each key with its value
/// as a field (`path.key`). Reports a node that is not a map, keys that are not plain text and
/// duplicated keys; those entries are left out.
std::vector<std::pair<std::string, Field>> ReadEntries(const Field& field, Diagnostics& diag);

/// The elements of a list field as fields (`path[i]`); reports a non-list node and a list of more
/// than `max_items` elements ("at most 1000 ..., got 5000").
std::optional<std::vector<Field>> ReadList(const Field& field, std::size_t max_items, Diagnostics& diag);

/// A finite number; reports non-scalars, quoted strings, tags other than !!int / !!float,
/// unparsable text, NaN and infinities.
std::optional<double> ReadNumber(const Field& field, Diagnostics& diag);

/// A finite number in [lo, hi]; `unit` ends the message ("must be in [0, 1000] m, got 1e+15").
std::optional<double> ReadNumberIn(const Field& field, double lo, double hi, const std::string& unit,
                                   Diagnostics& diag);

/// A list of exactly `count` finite numbers, each within [-bound, bound] (e.g. xy: 2, pose: 3).
std::optional<std::vector<double>> ReadNumbers(const Field& field, std::size_t count, double bound,
                                               const std::string& unit, Diagnostics& diag);

/// A finite number in (0, hi] ("must be > 0, got -0.1").
std::optional<double> ReadPositive(const Field& field, double hi, const std::string& unit, Diagnostics& diag);

/// A finite number in [0, hi].
std::optional<double> ReadNonNegative(const Field& field, double hi, const std::string& unit, Diagnostics& diag);

/// A decimal integer in [lo, hi] (optional sign, digits only: no 0x, no exponent, no fraction).
std::optional<std::int64_t> ReadInteger(const Field& field, std::int64_t lo, std::int64_t hi, Diagnostics& diag);

/// A decimal integer in [0, 2^64 - 1] (a seed).
std::optional<std::uint64_t> ReadUnsigned(const Field& field, Diagnostics& diag);

/// true or false (YAML 1.1 forms yes/no/on/off included), untagged or !!bool.
std::optional<bool> ReadBool(const Field& field, Diagnostics& diag);

/// A scalar read as text (plain numbers allowed, e.g. a name "42"), at most `max_chars` long.
std::optional<std::string> ReadString(const Field& field, std::size_t max_chars, Diagnostics& diag);

/// One of `choices` (exact, case-sensitive); returns its index.
std::optional<std::size_t> ReadChoice(const Field& field, const std::vector<std::string>& choices,
                                      Diagnostics& diag);

}  // namespace bipednav::sim::yaml
