#include "sim/scenario/scenario_loader.hpp"

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/scenario/scenario_reader.hpp"

namespace bipednav::sim {

const char* ToString(ObstacleShape shape) {
  return shape == ObstacleShape::kCylinder ? "cylinder" : "box";
}

const char* ToString(MotionMode mode) {
  switch (mode) {
    case MotionMode::kOnce:
      return "once";
    case MotionMode::kLoop:
      return "loop";
    case MotionMode::kPingpong:
      return "pingpong";
  }
  return "?";
}

const char* ToString(ControllerKind kind) {
  return kind == ControllerKind::kStandin ? "standin" : "digit";
}

Result<Scenario> ParseScenario(const std::string& yaml_text, const std::string& source_name) {
  yaml::Diagnostics diag(source_name);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    diag.Add(e.mark.is_null() ? 0 : e.mark.line + 1, "", "invalid YAML: " + e.msg);
    return MakeError(diag.Joined());
  }
  detail::SourceLines lines;
  Scenario scenario;
  try {
    scenario = detail::ReadScenario(root, diag, lines);
    if (diag.empty()) detail::CheckScenario(scenario, lines, diag);
  } catch (const std::exception& e) {  // not expected: the readers check before converting
    diag.Add(0, "", std::string("cannot read scenario: ") + e.what());
  }
  if (!diag.empty()) return MakeError(diag.Joined());
  scenario.source = source_name;
  return scenario;
}

Result<Scenario> LoadScenario(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return MakeError(path + ": cannot open scenario file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return MakeError(path + ": cannot open scenario file: " + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return MakeError(path + ": cannot read scenario file");
  return ParseScenario(text.str(), path);
}

}  // namespace bipednav::sim
