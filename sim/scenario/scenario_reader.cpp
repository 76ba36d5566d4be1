// Structural reading of the top level, robot, goals, success, nav and sensors
// (docs/scenario-format.md).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sim/scenario/scenario_reader.hpp"

namespace bipednav::sim::detail {
namespace {

using yaml::Diagnostics;
using yaml::Field;
using yaml::MapView;

/// [x, y, yaw]: x and y within kWorldBound (m), yaw within kAngleBound (rad).
std::optional<Pose2D> ReadPose(const Field& field, Diagnostics& diag) {
  const auto v = yaml::ReadNumbers(field, 3, std::numeric_limits<double>::max(), "", diag);
  if (!v) return std::nullopt;
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const double bound = i < 2 ? kWorldBound : kAngleBound;
    if (std::abs((*v)[i]) <= bound) continue;
    diag.Add(field.line, field.path + "[" + std::to_string(i) + "]",
             "must be in [-" + yaml::FormatNumber(bound) + ", " + yaml::FormatNumber(bound) + "] " +
                 (i < 2 ? "m (the world bound)" : "rad") + ", got " + yaml::FormatNumber((*v)[i]));
    ok = false;
  }
  if (!ok) return std::nullopt;
  return Pose2D{(*v)[0], (*v)[1], (*v)[2]};
}

bool IsNameChar(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; }

void ReadName(const Field& field, Diagnostics& diag, Scenario& s) {
  const auto name = yaml::ReadString(field, kMaxNameChars, diag);
  if (!name) return;
  if (name->empty() || !std::all_of(name->begin(), name->end(), IsNameChar)) {
    diag.Add(field.line, field.path, "must match [a-z0-9_]+, got " + yaml::Quote(*name));
    return;
  }
  s.name = *name;
}

void ReadSeed(const Field& field, Diagnostics& diag, Scenario& s) {
  if (const auto seed = yaml::ReadUnsigned(field, diag)) s.seed = *seed;
}

void ReadRobot(const Field& field, Diagnostics& diag, Scenario& s, SourceLines& lines) {
  const MapView robot(field, {"start", "controller"}, diag);
  if (!robot.is_map()) return;
  const Field start = robot.Require("start");
  lines.start = start.line;
  if (start.present()) {
    if (const auto pose = ReadPose(start, diag)) s.robot.start = *pose;
  }
  const Field controller = robot.Get("controller");
  if (controller.present()) {
    if (const auto i = yaml::ReadChoice(controller, {"standin", "digit"}, diag)) {
      s.robot.controller = *i == 0 ? ControllerKind::kStandin : ControllerKind::kDigit;
    }
  }
}

void ReadGoals(const Field& field, Diagnostics& diag, Scenario& s, SourceLines& lines) {
  const auto items = yaml::ReadList(field, kMaxGoals, diag);
  if (!items) return;
  if (items->empty()) {
    diag.Add(field.line, field.path, "needs at least one goal, got an empty list");
    return;
  }
  for (const Field& item : *items) {
    const MapView goal(item, {"time", "pose"}, diag);
    Goal g;
    lines.goal_poses.push_back(item.line);
    if (!goal.is_map()) continue;
    const Field time = goal.Get("time");
    if (time.present()) {
      if (const auto t = yaml::ReadNonNegative(time, kTimeBound, "s", diag)) {
        g.time = *t;
        if (!s.goals.empty() && g.time < s.goals.back().time) {
          diag.Add(time.line, time.path,
                   "goals must be sorted by time: " + yaml::FormatNumber(g.time) +
                       " comes after " + yaml::FormatNumber(s.goals.back().time));
        }
        if (s.duration > 0.0 && g.time >= s.duration) {
          diag.Add(time.line, time.path,
                   "must be < duration (" + yaml::FormatNumber(s.duration) + "), got " +
                       yaml::FormatNumber(g.time));
        }
      }
    }
    const Field pose = goal.Require("pose");
    if (pose.present()) {
      lines.goal_poses.back() = pose.line;
      if (const auto p = ReadPose(pose, diag)) g.pose = *p;
    }
    s.goals.push_back(g);
  }
}

void ReadSuccess(const Field& field, Diagnostics& diag, Scenario& s) {
  const MapView success(field, {"xy_tolerance", "yaw_tolerance"}, diag);
  if (!success.is_map()) return;
  const Field xy = success.Get("xy_tolerance");
  if (xy.present()) {
    if (const auto v = yaml::ReadPositive(xy, kWorldBound, "m", diag)) s.success.xy_tolerance = *v;
  }
  const Field yaw = success.Get("yaw_tolerance");
  if (yaw.present()) {
    if (const auto v = yaml::ReadPositive(yaw, kAngleBound, "rad", diag)) s.success.yaw_tolerance = *v;
  }
}

/// `nav` / `sensors`: kept raw (with their marks, for the lines of later messages); must be a
/// map (null, i.e. `nav:` with nothing, is an empty map).
YAML::Node ReadOverrides(const Field& field, Diagnostics& diag) {
  if (field.node.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!field.node.IsMap()) {
    diag.Add(field.line, field.path, "expected a map of overrides, got " +
                                         yaml::Describe(field.node));
    return YAML::Node(YAML::NodeType::Map);
  }
  return field.node;
}

}  // namespace

Scenario ReadScenario(const YAML::Node& root, Diagnostics& diag, SourceLines& lines) {
  Scenario s;
  const Field top{root, "", yaml::LineOf(root)};
  if (!root.IsMap()) {
    diag.Add(top.line, "", "expected a scenario (a map of keys), got " + yaml::Describe(root));
    return s;
  }
  const MapView map(top, {"name", "description", "seed", "duration", "world", "robot", "goals",
                          "success", "nav", "sensors"},
                    diag);
  const Field name = map.Require("name");
  if (name.present()) ReadName(name, diag, s);
  const Field description = map.Get("description");
  if (description.present()) {
    if (const auto d = yaml::ReadString(description, kMaxDescriptionChars, diag)) s.description = *d;
  }
  const Field seed = map.Get("seed");
  if (seed.present()) ReadSeed(seed, diag, s);
  const Field duration = map.Require("duration");
  if (duration.present()) {
    if (const auto d = yaml::ReadPositive(duration, kMaxDuration, "s", diag)) s.duration = *d;
  }
  const Field world = map.Get("world");
  if (world.present()) ReadWorld(world, diag, s, lines);
  const Field robot = map.Require("robot");
  if (robot.present()) ReadRobot(robot, diag, s, lines);
  const Field goals = map.Require("goals");
  if (goals.present()) ReadGoals(goals, diag, s, lines);
  const Field success = map.Get("success");
  if (success.present()) ReadSuccess(success, diag, s);
  const Field nav = map.Get("nav");
  if (nav.present()) s.nav = ReadOverrides(nav, diag);
  const Field sensors = map.Get("sensors");
  if (sensors.present()) s.sensors = ReadOverrides(sensors, diag);
  return s;
}

}  // namespace bipednav::sim::detail
