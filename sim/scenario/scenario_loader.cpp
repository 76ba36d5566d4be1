#include "sim/scenario/scenario_loader.hpp"

#include <exception>

#include "sim/input/bounded_file.hpp"
#include "sim/input/bounded_yaml.hpp"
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
  auto root = input::LoadBoundedYaml(yaml_text, source_name);
  if (!root) return MakeError(root.error());
  detail::SourceLines lines;
  Scenario scenario;
  try {
    scenario = detail::ReadScenario(*root, diag, lines);
    if (diag.empty()) detail::CheckScenario(scenario, lines, diag);
  } catch (const std::exception& e) {  // not expected: the readers check before converting
    diag.Add(0, "", std::string("cannot read scenario: ") + e.what());
  }
  if (!diag.empty()) return MakeError(diag.Joined());
  scenario.source = source_name;
  return scenario;
}

Result<Scenario> LoadScenario(const std::string& path) {
  auto text = input::ReadRegularFile(path, kMaxScenarioFileBytes, "scenario file");
  if (!text) return MakeError(text.error());
  return ParseScenario(*text, path);
}

}  // namespace bipednav::sim
