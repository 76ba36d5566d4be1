// Loading YAML that came from a user, safely. The text is first walked as a stream of parser
// events (no nodes are built) and refused, naming the line and the key path, when
//   - maps and lists nest deeper than `max_depth`;
//   - a scalar is longer than `max_scalar_chars`;
//   - the document would have more than `max_nodes` nodes once every alias is expanded (an
//     alias counts as the whole node it names, so a "billion laughs" file is refused before
//     anything expands), or an alias names a node that contains it (a cycle);
//   - a key is not a plain scalar (a list, map or alias as a key);
//   - a tag is not one of YAML's core tags (!!str, !!int, !!float, !!bool, !!null, !!map,
//     !!seq), or a collection carries a tag of another kind (!!map on a list, !!str on a map);
//   - the text holds a second document after the first.
// Only then is the node tree built (YAML::Load). Messages are `SOURCE:LINE: KEY.PATH: what`
// (LINE 1-based), the same form as the strict readers of yaml_reader.hpp. Whether a scalar's
// tag fits the value expected there (`duration: !!str 90`) is the readers' business.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

#include "nav/common/result.hpp"

namespace bipednav::sim::input {

struct YamlLimits {
  std::size_t max_depth = 16;           // nested maps and lists (a scenario needs 5)
  std::size_t max_nodes = 100000;       // nodes after alias expansion
  std::size_t max_scalar_chars = 10000; // characters of one scalar (a key or a value)
};

/// The first (only) document of `text` as a node tree; `source` names the file in messages.
Result<YAML::Node> LoadBoundedYaml(const std::string& text, const std::string& source, const YamlLimits& limits = {});

/// YAML's core tags as yaml-cpp reports them ("tag:yaml.org,2002:str"), and how a message names
/// them ("!!str"). An untagged plain scalar has tag "?", an untagged quoted one "!".
inline constexpr const char* kCoreTagPrefix = "tag:yaml.org,2002:";
std::string TagName(const std::string& tag);

}  // namespace bipednav::sim::input
