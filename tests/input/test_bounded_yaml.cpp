// LoadBoundedYaml: the limits are enforced on the event stream, before any node is built, and
// every refusal names the line and the key path.
#include <gtest/gtest.h>

#include <string>

#include "sim/input/bounded_yaml.hpp"

namespace bipednav::sim::input {
namespace {

std::string Refusal(const std::string& text, const YamlLimits& limits = {}) {
  auto r = LoadBoundedYaml(text, "f.yaml", limits);
  EXPECT_FALSE(r.ok()) << text;
  return r.ok() ? std::string() : r.error();
}

TEST(BoundedYaml, AcceptsOrdinaryYamlAndKeepsMarks) {
  auto r = LoadBoundedYaml("a: 1\nb:\n  c: [1, 2, {d: x}]\n", "f.yaml");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ((*r)["b"]["c"][2]["d"].as<std::string>(), "x");
  EXPECT_EQ((*r)["b"]["c"].Mark().line, 2);  // 0-based: the third line
  EXPECT_TRUE(LoadBoundedYaml("", "f.yaml").ok());
}

TEST(BoundedYaml, DepthLimitNamesThePathAndLine) {
  YamlLimits limits;
  limits.max_depth = 3;
  EXPECT_TRUE(LoadBoundedYaml("a: {b: [1]}\n", "f.yaml", limits).ok());  // map, map, list: 3
  EXPECT_EQ(Refusal("x: 1\na: {b: [[1]]}\n", limits), "f.yaml:2: a.b[0]: maps and lists nest deeper than 3 levels (the limit)");
  // 100 000 levels: refused at level 17 by default, no recursion into the rest.
  const std::string deep = "nav: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_NE(Refusal(deep).find("nest deeper than 16 levels"), std::string::npos);
}

TEST(BoundedYaml, ScalarLengthLimitForValuesAndKeys) {
  YamlLimits limits;
  limits.max_scalar_chars = 10;
  EXPECT_EQ(Refusal("name: " + std::string(11, 'a') + "\n", limits),
            "f.yaml:1: name: a value of 11 characters (the limit is 10)");
  EXPECT_EQ(Refusal("w:\n  " + std::string(11, 'k') + ": 1\n", limits),
            "f.yaml:2: w: a key of 11 characters (the limit is 10)");
}

TEST(BoundedYaml, AliasesCountAsTheNodesTheyName) {
  YamlLimits limits;
  limits.max_nodes = 12;
  // Root map 1 + keys a, b 2 + list 1 + 3 elements = 7; the alias adds the list's 4 nodes: 11.
  EXPECT_TRUE(LoadBoundedYaml("a: &l [1, 2, 3]\nb: *l\n", "f.yaml", limits).ok());
  // One more alias: 1 key + 4 = 16 > 12.
  EXPECT_EQ(Refusal("a: &l [1, 2, 3]\nb: *l\nc: *l\n", limits),
            "f.yaml:3: c: the document has more than 12 nodes once its aliases are expanded (the limit)");
}

TEST(BoundedYaml, BillionLaughsIsRefusedBeforeExpansion) {
  std::string text = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 9; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 9; ++j) text += std::string(j ? ", " : "") + "*a" + std::to_string(i - 1);
    text += "]\n";
  }
  const std::string e = Refusal(text);  // 9^9 = 387 million nodes if expanded
  EXPECT_NE(e.find("more than 100000 nodes once its aliases are expanded"), std::string::npos) << e;
}

TEST(BoundedYaml, AliasCycleIsRefused) {
  EXPECT_EQ(Refusal("name: x\nnav: &n {x: *n}\n"), "f.yaml:2: nav.x: an alias names the node that contains it (a cycle)");
  EXPECT_EQ(Refusal("a: &l [1, [2, *l]]\n"), "f.yaml:1: a[1][1]: an alias names the node that contains it (a cycle)");
}

TEST(BoundedYaml, KeysMustBePlainScalars) {
  EXPECT_EQ(Refusal("nav:\n  max_vel_x: 0.3\n  ? [a, b]\n  : 3\n"), "f.yaml:3: nav: keys must be plain names, got a list");
  EXPECT_EQ(Refusal("a: &k x\n*k : 3\n"), "f.yaml:2: keys must be plain names, got an alias");
}

TEST(BoundedYaml, OnlyCoreTagsThatFitTheNode) {
  EXPECT_TRUE(LoadBoundedYaml("a: !!str 1\nb: !!int 2\nc: !!map {x: 1}\nd: !!seq [1]\ne: !!float 1\n", "f.yaml").ok());
  EXPECT_EQ(Refusal("a: !foo 3\n"), "f.yaml:1: a: unsupported tag !foo (only !!str, !!int, !!float, !!bool, !!null, !!map, !!seq)");
  EXPECT_EQ(Refusal("a: !!binary aGVsbG8=\n"), "f.yaml:1: a: unsupported tag !!binary (only !!str, !!int, !!float, !!bool, !!null, !!map, !!seq)");
  EXPECT_EQ(Refusal("robot: !!seq {start: [0, 0, 0]}\n"), "f.yaml:1: robot: the tag !!seq contradicts the value, a map");
  EXPECT_EQ(Refusal("a: !!str [1]\n"), "f.yaml:1: a: the tag !!str contradicts the value, a list");
}

TEST(BoundedYaml, OneDocumentPerFile) {
  EXPECT_EQ(Refusal("a: 1\n---\nb: 2\n"), "f.yaml:2: a second YAML document starts here (one document per file)");
}

TEST(BoundedYaml, SyntaxErrorsKeepTheirLineAndNoControlCharacters) {
  EXPECT_EQ(Refusal("a: [1, 2\nb: 3\n").rfind("f.yaml:", 0), 0u);
  const std::string e = Refusal("a: \"\\\x01\"\n");
  EXPECT_EQ(e, "f.yaml:1: invalid YAML: unknown escape character: \\x01");
}

TEST(BoundedYaml, TagNames) {
  EXPECT_EQ(TagName("tag:yaml.org,2002:str"), "!!str");
  EXPECT_EQ(TagName("!local"), "!local");
}

}  // namespace
}  // namespace bipednav::sim::input
