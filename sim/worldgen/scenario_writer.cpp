#include "sim/worldgen/scenario_writer.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace bipednav::sim {
namespace {

std::string Pair(const Eigen::Vector2d& p) { return "[" + FormatFixed3(p.x()) + ", " + FormatFixed3(p.y()) + "]"; }

std::string Pose(const Pose2D& p) {
  return "[" + FormatFixed3(p.x) + ", " + FormatFixed3(p.y) + ", " + FormatFixed3(p.yaw) + "]";
}

/// The shape keys of an obstacle, "shape: cylinder, radius: 0.2, height: 1.5" (no braces).
std::string ShapeKeys(const Obstacle& o) {
  std::string s = std::string("shape: ") + ToString(o.shape);
  if (o.shape == ObstacleShape::kCylinder) {
    s += ", radius: " + FormatFixed3(o.radius);
  } else {
    s += ", size: " + Pair(o.size);
  }
  s += ", height: " + FormatFixed3(o.height);
  if (o.shape == ObstacleShape::kBox && o.yaw != 0.0) s += ", yaw: " + FormatFixed3(o.yaw);
  return s;
}

std::string Lifetime(const Obstacle& o) {
  std::string s;
  if (o.appear != 0.0) s += ", appear: " + FormatFixed3(o.appear);
  if (std::isfinite(o.vanish)) s += ", vanish: " + FormatFixed3(o.vanish);
  return s;
}

void WriteObstacle(std::ostringstream& out, const Obstacle& o) {
  if (!o.is_dynamic()) {
    out << "    - {" << ShapeKeys(o) << ", xy: " << Pair(o.xy) << Lifetime(o) << "}\n";
    return;
  }
  const ObstacleMotion& m = *o.motion;
  out << "    - {" << ShapeKeys(o) << Lifetime(o) << ",\n       motion: {waypoints: [";
  for (std::size_t i = 0; i < m.waypoints.size(); ++i) out << (i ? ", " : "") << Pair(m.waypoints[i]);
  out << "], speed: " << FormatFixed3(m.speed) << ", start: " << FormatFixed3(m.start)
      << ", mode: " << ToString(m.mode) << "}}\n";
}

/// A YAML double-quoted string (descriptions are plain text; quotes and backslashes escaped).
std::string Quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') q += '\\';
    q += (c == '\n') ? ' ' : c;
  }
  return q + "\"";
}

}  // namespace

std::string FormatFixed3(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3f", value);
  std::string s = buffer;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string WriteScenarioYaml(const Scenario& s, const std::string& header) {
  std::ostringstream out;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << "#" << (line.empty() ? "" : " ") << line << "\n";
  out << "name: " << s.name << "\n";
  if (!s.description.empty()) out << "description: " << Quoted(s.description) << "\n";
  out << "seed: " << s.seed << "\n";
  out << "duration: " << FormatFixed3(s.duration) << "\n";
  if (s.walls || !s.obstacles.empty()) {
    out << "world:\n";
    if (s.walls) out << "  walls: [" << Pair(s.walls->min) << ", " << Pair(s.walls->max) << "]\n";
    if (!s.obstacles.empty()) {
      out << "  obstacles:\n";
      for (const Obstacle& o : s.obstacles) WriteObstacle(out, o);
    }
  }
  out << "robot:\n  start: " << Pose(s.robot.start) << "\n";
  if (s.robot.controller != ControllerKind::kStandin) out << "  controller: " << ToString(s.robot.controller) << "\n";
  out << "goals:\n";
  for (const Goal& g : s.goals) out << "  - {time: " << FormatFixed3(g.time) << ", pose: " << Pose(g.pose) << "}\n";
  const SuccessCriteria defaults;
  if (s.success.xy_tolerance != defaults.xy_tolerance || s.success.yaw_tolerance != defaults.yaw_tolerance) {
    out << "success: {xy_tolerance: " << FormatFixed3(s.success.xy_tolerance)
        << ", yaw_tolerance: " << FormatFixed3(s.success.yaw_tolerance) << "}\n";
  }
  return out.str();
}

}  // namespace bipednav::sim
