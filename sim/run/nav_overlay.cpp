#include "sim/run/nav_overlay.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world/world_xml.hpp"

namespace bipednav::sim {
namespace {

render::CellLayer Cells(const CostGrid& grid, std::uint8_t lo, std::uint8_t hi, double z, render::Rgba color) {
  render::CellLayer layer;
  layer.cell_size = grid.geometry.resolution;
  layer.z = z;
  layer.color = color;
  for (std::size_t k = 0; k < grid.cells.size(); ++k) {
    const std::uint8_t c = grid.cells[k];
    if (c < lo || c > hi) continue;
    const Cell cell = grid.geometry.CellOf(k);
    layer.centers.emplace_back(grid.geometry.CellCenterX(cell.i), grid.geometry.CellCenterY(cell.j));
  }
  return layer;
}

render::Rgba Color(const float (&c)[4]) { return {c[0], c[1], c[2], c[3]}; }

// Dashes of `dash` m every `period` m along the polyline.
void AddDashes(const std::vector<Eigen::Vector2d>& points, double dash, double period, std::vector<render::Polyline>* out) {
  double phase = 0.0;  // distance along the current period
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Eigen::Vector2d a = points[k - 1], d = points[k] - a;
    const double length = d.norm();
    if (length <= 0.0) continue;
    for (double s = 0.0; s < length;) {
      const double step = std::min(length - s, phase < dash ? dash - phase : period - phase);
      if (phase < dash) {
        render::Polyline p;
        p.points = {a + d * (s / length), a + d * ((s + step) / length)};
        p.color = kColorMoverPath;
        p.width = 0.035;
        p.z = 0.015;
        out->push_back(std::move(p));
      }
      s += step;
      phase = std::fmod(phase + step, period);
    }
  }
}

}  // namespace

std::vector<render::Polyline> MoverPaths(const Scenario& scenario) {
  std::vector<render::Polyline> out;
  for (const Obstacle& o : scenario.obstacles) {
    if (!o.motion || o.motion->waypoints.size() < 2) continue;
    std::vector<Eigen::Vector2d> points = o.motion->waypoints;
    if (o.motion->mode == MotionMode::kLoop) points.push_back(points.front());
    AddDashes(points, 0.2, 0.35, &out);
  }
  return out;
}

std::vector<render::LegendEntry> NavOverlayLegend(const Scenario& scenario) {
  using render::LegendMark;
  std::vector<render::LegendEntry> legend = {
      {LegendMark::kSquare, render::kColorGlobalMap, "global map"},
      {LegendMark::kSquare, render::kColorLocalObstacle, "local obstacles"},
      {LegendMark::kSquare, {0.1F, 0.3F, 1.0F, 1.0F}, "inflated"},
      {LegendMark::kLine, render::kColorGlobalPath, "global path"},
      {LegendMark::kLine, render::kColorTebTrajectory, "TEB trajectory"},
      {LegendMark::kLine, render::kColorTravelled, "route walked"},
      {LegendMark::kRing, render::kColorGoalRed, "current goal"},
  };
  if (scenario.goals.size() > 1) legend.push_back({LegendMark::kRing, render::kColorGoalBlue, "other goals"});
  legend.push_back({LegendMark::kArrow, render::kColorOdometry, "estimate"});
  legend.push_back({LegendMark::kArrow, kColorStart, "start"});
  const auto any = [&](const auto& pred) { return std::any_of(scenario.obstacles.begin(), scenario.obstacles.end(), pred); };
  if (any([](const Obstacle& o) { return o.motion.has_value(); })) {
    legend.push_back({LegendMark::kDashed, kColorMoverPath, "mover path"});
  }
  if (any([](const Obstacle& o) { return o.shape == ObstacleShape::kCylinder; })) {
    legend.push_back({LegendMark::kSquare, Color(kCylinderRgba), "cylinder"});
  }
  if (any([](const Obstacle& o) { return o.shape == ObstacleShape::kBox; })) {
    legend.push_back({LegendMark::kSquare, Color(kBoxRgba), "box"});
  }
  if (scenario.walls) legend.push_back({LegendMark::kSquare, Color(kWallRgba), "wall"});
  return legend;
}

render::OverlayScene BuildNavOverlay(const OverlayInputs& in) {
  render::OverlayScene o;
  const nav::Navigator& n = in.navigator;
  o.cells.push_back(Cells(n.maps().global_map().grid(), cost::kLethal, cost::kLethal, 0.004, render::kColorGlobalMap));
  o.cells.push_back(Cells(n.maps().local_map().grid(), 100, cost::kInscribed, 0.008, render::kColorInflated));
  o.cells.push_back(Cells(n.maps().local_map().grid(), cost::kLethal, cost::kLethal, 0.012, render::kColorLocalObstacle));
  render::Polyline global_path;
  for (const Pose2D& p : n.executive().path()) global_path.points.emplace_back(p.x, p.y);
  global_path.z = 0.02;
  o.polylines.push_back(global_path);
  if (const planning::TebTrajectory* teb = n.local_plan().Selected()) {
    render::Polyline band;
    band.color = render::kColorTebTrajectory;
    band.z = 0.03;
    for (const auto& p : teb->poses) band.points.emplace_back(p.pose.x, p.pose.y);
    o.polylines.push_back(band);
  }
  render::Polyline travelled;
  travelled.points = in.travelled;
  travelled.color = render::kColorTravelled;
  travelled.z = 0.025;
  travelled.width = 0.03;
  o.polylines.push_back(travelled);
  for (render::Polyline& dash : MoverPaths(in.scenario)) o.polylines.push_back(std::move(dash));
  for (int i = 0; i < static_cast<int>(in.scenario.goals.size()); ++i) {
    render::Circle c;
    c.center = Eigen::Vector2d(in.scenario.goals[i].pose.x, in.scenario.goals[i].pose.y);
    c.radius = in.scenario.success.xy_tolerance;
    c.color = i == in.goal_index ? render::kColorGoalRed : render::kColorGoalBlue;
    o.circles.push_back(c);
  }
  render::Arrow start;
  start.origin = Eigen::Vector2d(in.scenario.robot.start.x, in.scenario.robot.start.y);
  start.yaw = in.scenario.robot.start.yaw;
  start.length = 0.35;
  start.width = 0.06;
  start.z = 0.018;
  start.color = kColorStart;
  o.arrows.push_back(start);
  render::Arrow estimate;
  const Pose2D p = n.EstimatedPose();
  estimate.origin = Eigen::Vector2d(p.x, p.y);
  estimate.yaw = p.yaw;
  estimate.z = 1.2;  // above the robot's head, so the chase camera sees it beside the body
  o.arrows.push_back(estimate);
  return o;
}

}  // namespace bipednav::sim
