// Strict YAML reading helpers for the scenario loader and the sweep manifest reader
// (tools/sweep/manifest.hpp): every problem is collected as one message
// `FILE:LINE: KEY.PATH: what is wrong` (LINE is 1-based and omitted when yaml-cpp has no mark).
// Other parts of bipednav read scenarios through scenario_loader.hpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bipednav::sim::yaml {

/// The collected error messages for one source file.
class Diagnostics {
 public:
  explicit Diagnostics(std::string source) : source_(std::move(source)) {}

  /// Records `source:line: path: what` (`line` <= 0: no line; empty path: no path part).
  void Add(int line, const std::string& path, const std::string& what);
  bool empty() const { return messages_.empty(); }
  std::size_t size() const { return messages_.size(); }
  const std::vector<std::string>& messages() const { return messages_; }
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
/// or the scalar quoted.
std::string Describe(const YAML::Node& node);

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

/// The elements of a list field as fields (`path[i]`); reports a non-list node.
std::optional<std::vector<Field>> ReadList(const Field& field, Diagnostics& diag);

/// A finite number; reports non-scalars, quoted strings, unparsable text, NaN and infinities.
std::optional<double> ReadNumber(const Field& field, Diagnostics& diag);

/// A list of exactly `count` finite numbers (e.g. xy: 2, pose: 3).
std::optional<std::vector<double>> ReadNumbers(const Field& field, std::size_t count,
                                               Diagnostics& diag);

/// A finite number > 0 ("must be > 0, got -0.1").
std::optional<double> ReadPositive(const Field& field, Diagnostics& diag);

/// A finite number >= 0.
std::optional<double> ReadNonNegative(const Field& field, Diagnostics& diag);

/// A non-negative integer of at most 19 digits written plainly (no quotes, sign, point or
/// exponent), e.g. a seed.
std::optional<std::uint64_t> ReadUnsigned(const Field& field, Diagnostics& diag);

/// A scalar read as text (numbers allowed, e.g. a name "42").
std::optional<std::string> ReadString(const Field& field, Diagnostics& diag);

/// One of `choices` (exact, case-sensitive); returns its index.
std::optional<std::size_t> ReadChoice(const Field& field, const std::vector<std::string>& choices,
                                      Diagnostics& diag);

}  // namespace bipednav::sim::yaml
