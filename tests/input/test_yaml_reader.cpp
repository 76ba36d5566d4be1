// The strict readers: types, tags, ranges, integer forms, quoting of values in messages.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "sim/input/bounded_yaml.hpp"
#include "sim/input/printable.hpp"
#include "sim/input/yaml_reader.hpp"

namespace bipednav::sim::yaml {
namespace {

/// Reads `value` (the YAML text of one value) with `read`; returns the result and the message.
template <typename Read>
auto ReadValue(const std::string& value, const Read& read, std::string* message) {
  auto root = input::LoadBoundedYaml("v: " + value + "\n", "f.yaml");
  EXPECT_TRUE(root.ok()) << root.error();
  Diagnostics diag("f.yaml");
  const Field field{(*root)["v"], "v", 1};
  auto out = read(field, diag);
  *message = diag.Joined();
  return out;
}

TEST(YamlReader, NumbersRefuseQuotedAndContradictingTags) {
  std::string m;
  const auto num = [](const Field& f, Diagnostics& d) { return ReadNumber(f, d); };
  EXPECT_EQ(ReadValue("1.5", num, &m), std::optional<double>(1.5));
  EXPECT_EQ(ReadValue("!!float 2", num, &m), std::optional<double>(2.0));
  EXPECT_EQ(ReadValue("!!int 3", num, &m), std::optional<double>(3.0));
  EXPECT_FALSE(ReadValue("!!str 90", num, &m).has_value());  // the tag says text: not a number
  EXPECT_EQ(m, "f.yaml:1: v: expected a number, got '90' tagged !!str");
  EXPECT_FALSE(ReadValue("\"90\"", num, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v: expected a number, got the string '90'");
  EXPECT_FALSE(ReadValue("!!bool 1", num, &m).has_value());
  EXPECT_FALSE(ReadValue(".nan", num, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v: must be a finite number, got .nan");
}

TEST(YamlReader, RangesAndWorldBounds) {
  std::string m;
  const auto in_range = [](const Field& f, Diagnostics& d) { return ReadNumberIn(f, 0.0, 1000.0, "m", d); };
  EXPECT_FALSE(ReadValue("1e15", in_range, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v: must be in [0, 1000] m, got 1e+15");
  const auto positive = [](const Field& f, Diagnostics& d) { return ReadPositive(f, 10.0, "s", d); };
  EXPECT_FALSE(ReadValue("0", positive, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v: must be > 0, got 0");
  EXPECT_FALSE(ReadValue("11", positive, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v: must be in (0, 10] s, got 11");
  const auto pair = [](const Field& f, Diagnostics& d) { return ReadNumbers(f, 2, 5.0, "m", d); };
  EXPECT_FALSE(ReadValue("[1, 6]", pair, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v[1]: must be in [-5, 5] m, got 6");
}

TEST(YamlReader, IntegersAreDecimalDigitsOnly) {
  std::string m;
  const auto integer = [](const Field& f, Diagnostics& d) { return ReadInteger(f, -5, 9, d); };
  EXPECT_EQ(ReadValue("7", integer, &m), std::optional<std::int64_t>(7));
  EXPECT_EQ(ReadValue("-5", integer, &m), std::optional<std::int64_t>(-5));
  for (const char* bad : {"0x3", "3.0", "1e1", "\"3\"", "!!str 3", "99999999999999999999999", "three"}) {
    EXPECT_FALSE(ReadValue(bad, integer, &m).has_value()) << bad;
  }
  EXPECT_FALSE(ReadValue("10", integer, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v: must be in [-5, 9], got 10");
  const auto seed = [](const Field& f, Diagnostics& d) { return ReadUnsigned(f, d); };
  EXPECT_EQ(ReadValue("18446744073709551615", seed, &m), std::optional<std::uint64_t>(18446744073709551615ull));
  EXPECT_FALSE(ReadValue("18446744073709551616", seed, &m).has_value());
  EXPECT_FALSE(ReadValue("-1", seed, &m).has_value());
}

TEST(YamlReader, BooleansTextAndChoices) {
  std::string m;
  const auto flag = [](const Field& f, Diagnostics& d) { return ReadBool(f, d); };
  EXPECT_EQ(ReadValue("true", flag, &m), std::optional<bool>(true));
  EXPECT_EQ(ReadValue("!!bool false", flag, &m), std::optional<bool>(false));
  EXPECT_FALSE(ReadValue("\"true\"", flag, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v: expected true or false, got the string 'true'");
  const auto text = [](const Field& f, Diagnostics& d) { return ReadString(f, 5, d); };
  EXPECT_EQ(ReadValue("\"42\"", text, &m), std::optional<std::string>("42"));
  EXPECT_EQ(ReadValue("42", text, &m), std::optional<std::string>("42"));
  EXPECT_FALSE(ReadValue("!!int 42", text, &m).has_value());
  EXPECT_FALSE(ReadValue("abcdef", text, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v: at most 5 characters, got 6");
  const auto choice = [](const Field& f, Diagnostics& d) { return ReadChoice(f, {"once", "loop"}, d); };
  EXPECT_EQ(ReadValue("loop", choice, &m), std::optional<std::size_t>(1));
  EXPECT_FALSE(ReadValue("Loop", choice, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v: must be one of once | loop, got 'Loop'");
}

TEST(YamlReader, ListsAreBounded) {
  std::string m;
  const auto list = [](const Field& f, Diagnostics& d) { return ReadList(f, 3, d); };
  EXPECT_EQ(ReadValue("[1, 2, 3]", list, &m)->size(), 3u);
  EXPECT_FALSE(ReadValue("[1, 2, 3, 4]", list, &m).has_value());
  EXPECT_EQ(m, "f.yaml:1: v: at most 3 entries, got 4");
}

TEST(YamlReader, LongAndControlCharacterValuesAreShortenedAndEscaped) {
  std::string m;
  const auto num = [](const Field& f, Diagnostics& d) { return ReadNumber(f, d); };
  ReadValue(std::string(5000, 'x'), num, &m);  // a 10 MB value used to be echoed whole
  EXPECT_EQ(m, "f.yaml:1: v: expected a number, got '" + std::string(kQuoteChars, 'x') + "...' (5000 characters)");
  EXPECT_EQ(input::Printable("a\nb\tc\x1b[0m", 100), "a\\nb\\tc\\x1b[0m");
  EXPECT_EQ(input::Printable(std::string(100, '\x01'), 10), "\\x01\\x01\\x...");
  EXPECT_LE(input::Printable(std::string(100, '\x01'), 10).size(), 13u);
}

TEST(YamlReader, EntriesOfAnOpenMapKeepKeyLines) {
  auto root = input::LoadBoundedYaml("nav:\n  a: 1\n  b:\n  a: 2\n", "f.yaml");
  ASSERT_TRUE(root.ok()) << root.error();
  Diagnostics diag("f.yaml");
  const auto entries = ReadEntries(Field{(*root)["nav"], "nav", 2}, diag);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].second.path, "nav.a");
  EXPECT_EQ(entries[1].second.line, 3);  // a null value takes its key's line
  EXPECT_EQ(diag.Joined(), "f.yaml:4: nav.a: duplicate key");
}

}  // namespace
}  // namespace bipednav::sim::yaml
