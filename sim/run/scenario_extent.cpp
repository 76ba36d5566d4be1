#include "sim/run/scenario_extent.hpp"

#include <cmath>
#include <vector>

#include "sim/world/world_xml.hpp"

namespace bipednav::sim {
namespace {

// Grows `b` by the footprint of `o` centred at `c` (a box's rotated corners; a cylinder's disc).
void AddFootprint(const Obstacle& o, const Eigen::Vector2d& c, render::WorldBounds* b) {
  std::vector<Eigen::Vector2d> corners;
  if (o.shape == ObstacleShape::kCylinder) {
    corners = {c - Eigen::Vector2d::Constant(o.radius), c + Eigen::Vector2d::Constant(o.radius)};
  } else {
    const Eigen::Vector2d ex(std::cos(o.yaw), std::sin(o.yaw)), ey(-std::sin(o.yaw), std::cos(o.yaw));
    for (double sx : {-0.5, 0.5}) {
      for (double sy : {-0.5, 0.5}) corners.push_back(c + sx * o.size.x() * ex + sy * o.size.y() * ey);
    }
  }
  *b = render::Including(*b, corners);
}

void AddDisc(const Eigen::Vector2d& c, double r, render::WorldBounds* b) {
  *b = render::Including(*b, {c - Eigen::Vector2d::Constant(r), c + Eigen::Vector2d::Constant(r)});
}

}  // namespace

render::WorldBounds ScenarioExtent(const Scenario& s) {
  const Eigen::Vector2d start(s.robot.start.x, s.robot.start.y);
  render::WorldBounds b{start, start};
  AddDisc(start, kRobotFootprintRadius, &b);
  for (const Goal& g : s.goals) AddDisc(Eigen::Vector2d(g.pose.x, g.pose.y), kRobotFootprintRadius, &b);
  for (const Obstacle& o : s.obstacles) {
    AddFootprint(o, o.xy, &b);
    if (o.motion) {
      for (const Eigen::Vector2d& w : o.motion->waypoints) AddFootprint(o, w, &b);
    }
  }
  if (s.walls) {
    const Eigen::Vector2d t = Eigen::Vector2d::Constant(kWallThickness);
    b = render::Including(b, {s.walls->min - t, s.walls->max + t});
  }
  return b;
}

}  // namespace bipednav::sim
