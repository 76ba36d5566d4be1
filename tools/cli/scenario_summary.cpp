#include "tools/cli/scenario_summary.hpp"

#include <cmath>
#include <sstream>

namespace bipednav::cli {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string Xy(const Eigen::Vector2d& p) { return "[" + Num(p.x()) + ", " + Num(p.y()) + "]"; }

std::string PoseText(const Pose2D& p) {
  return "[" + Num(p.x) + ", " + Num(p.y) + ", " + Num(p.yaw) + "]";
}

std::string ShapeText(const sim::Obstacle& o) {
  if (o.shape == sim::ObstacleShape::kCylinder) return "cylinder r " + Num(o.radius) + " m";
  return "box " + Num(o.size.x()) + " x " + Num(o.size.y()) + " m";
}

std::string TimesText(const sim::Obstacle& o) {
  if (o.appear <= 0.0 && std::isinf(o.vanish)) return "";
  std::string s = ", present from t = " + Num(o.appear) + " s";
  if (!std::isinf(o.vanish)) s += " until t = " + Num(o.vanish) + " s";
  return s;
}

}  // namespace

std::string FormatScenarioSummary(const sim::Scenario& s) {
  std::ostringstream out;
  out << "  name:      " << s.name << "\n";
  if (!s.description.empty()) out << "  about:     " << s.description << "\n";
  out << "  duration:  " << Num(s.duration) << " s, seed " << s.seed << ", controller "
      << sim::ToString(s.robot.controller) << "\n";
  if (s.walls) {
    const Eigen::Vector2d extent = s.walls->max - s.walls->min;
    out << "  walls:     " << Xy(s.walls->min) << " .. " << Xy(s.walls->max) << " ("
        << Num(extent.x()) << " m x " << Num(extent.y()) << " m)\n";
  } else {
    out << "  walls:     none\n";
  }
  int n_static = 0;
  int n_dynamic = 0;
  for (const sim::Obstacle& o : s.obstacles) (o.is_dynamic() ? n_dynamic : n_static)++;
  out << "  obstacles: " << n_static << " static, " << n_dynamic << " dynamic\n";
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const sim::Obstacle& o = s.obstacles[i];
    const std::string times = TimesText(o);
    if (!o.is_dynamic() && times.empty()) continue;
    out << "    [" << i << "] " << ShapeText(o);
    if (o.social_force) {
      const sim::SocialForceMotion& m = *o.social_force;
      out << ", social_force " << Xy(o.xy) << " -> " << Xy(m.goal) << " at " << Num(m.desired_speed) << " m/s from t = "
          << Num(m.start) << " s";
    } else if (o.motion) {
      const sim::ObstacleMotion& m = *o.motion;
      out << ", " << sim::ToString(m.mode) << " " << Xy(m.waypoints.front());
      for (std::size_t w = 1; w < m.waypoints.size(); ++w) out << " -> " << Xy(m.waypoints[w]);
      out << " at " << Num(m.speed) << " m/s from t = " << Num(m.start) << " s";
    } else {
      out << " at " << Xy(o.xy);
    }
    out << times << "\n";
  }
  out << "  start:     " << PoseText(s.robot.start) << "\n";
  out << "  goals:     " << s.goals.size() << "\n";
  for (const sim::Goal& g : s.goals) {
    out << "    t = " << Num(g.time) << " s: " << PoseText(g.pose) << "\n";
  }
  out << "  success:   within " << Num(s.success.xy_tolerance) << " m and "
      << Num(s.success.yaw_tolerance) << " rad\n";
  return out.str();
}

}  // namespace bipednav::cli
