// Geometric checks on a structurally valid scenario: the robot footprint at the start pose and
// at every goal against the walls and the obstacles (see scenario_loader.hpp for the rules).
#include <string>

#include "sim/scenario/footprint.hpp"
#include "sim/scenario/obstacle_motion.hpp"
#include "sim/scenario/scenario_reader.hpp"

namespace bipednav::sim::detail {
namespace {

using yaml::FormatNumber;

std::string Point(const Eigen::Vector2d& p) {
  return "[" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + "]";
}

std::string Describe(const Obstacle& o, std::size_t index, const Eigen::Vector2d& at) {
  return "world.obstacles[" + std::to_string(index) + "] (" + ToString(o.shape) + " at " +
         Point(at) + ")";
}

/// "(0.05 m from its surface)", or "(the point is inside it)" for a gap of 0.
std::string GapText(double gap) {
  if (gap <= 0.0) return "(the point is inside it)";
  return "(" + FormatNumber(gap) + " m from its surface)";
}

std::string FootprintText() {
  return "the robot footprint (radius " + FormatNumber(kRobotFootprintRadius) + " m)";
}

/// Reports a pose whose position lies outside the walls or whose footprint crosses them.
void CheckWalls(const Scenario& s, const Eigen::Vector2d& p, int line, const std::string& path,
                const std::string& what, yaml::Diagnostics& diag) {
  if (!s.walls) return;
  const double inside = DistanceInsideWalls(*s.walls, p);
  const std::string walls = "[" + Point(s.walls->min) + ", " + Point(s.walls->max) + "]";
  if (inside < 0.0) {
    diag.Add(line, path, what + " " + Point(p) + " is outside the walls " + walls);
  } else if (inside < kRobotFootprintRadius) {
    diag.Add(line, path,
             FootprintText() + " at " + what + " " + Point(p) + " crosses the walls " + walls +
                 " (" + FormatNumber(inside) + " m from a wall)");
  }
}

/// True when the obstacle exists at some time in [from, to).
bool PresentDuring(const Obstacle& o, double from, double to) {
  return from < to && o.appear < to && o.vanish > from;
}

void CheckStart(const Scenario& s, const SourceLines& lines, yaml::Diagnostics& diag) {
  const Eigen::Vector2d start(s.robot.start.x, s.robot.start.y);
  CheckWalls(s, start, lines.start, "robot.start", "start", diag);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    const ObstacleState state = StateAt(o, 0.0);
    if (!state.present) continue;
    const Eigen::Vector2d at(state.x, state.y);
    const double gap = DistanceToObstacle(o, at, start);
    if (gap < kRobotFootprintRadius) {
      diag.Add(lines.start, "robot.start",
               FootprintText() + " at the start " + Point(start) + " overlaps " +
                   Describe(o, i, at) + " at t = 0 " + GapText(gap));
    }
  }
}

void CheckGoals(const Scenario& s, const SourceLines& lines, yaml::Diagnostics& diag) {
  for (std::size_t g = 0; g < s.goals.size(); ++g) {
    const Goal& goal = s.goals[g];
    const Eigen::Vector2d p(goal.pose.x, goal.pose.y);
    const std::string path = "goals[" + std::to_string(g) + "].pose";
    const int line = g < lines.goal_poses.size() ? lines.goal_poses[g] : 0;
    CheckWalls(s, p, line, path, "goal", diag);
    const double active_until = g + 1 < s.goals.size() ? s.goals[g + 1].time : s.duration;
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      const Obstacle& o = s.obstacles[i];
      if (o.is_dynamic() || !PresentDuring(o, goal.time, active_until)) continue;
      const double gap = DistanceToObstacle(o, o.xy, p);
      if (gap < kRobotFootprintRadius) {
        diag.Add(line, path,
                 FootprintText() + " at the goal " + Point(p) + " overlaps static " +
                     Describe(o, i, o.xy) + " " + GapText(gap));
      }
    }
  }
}

}  // namespace

void CheckScenario(const Scenario& s, const SourceLines& lines, yaml::Diagnostics& diag) {
  CheckStart(s, lines, diag);
  CheckGoals(s, lines, diag);
}

}  // namespace bipednav::sim::detail
