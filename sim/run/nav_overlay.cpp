#include "sim/run/nav_overlay.hpp"

#include <cmath>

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

}  // namespace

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
  for (int i = 0; i < static_cast<int>(in.scenario.goals.size()); ++i) {
    render::Circle c;
    c.center = Eigen::Vector2d(in.scenario.goals[i].pose.x, in.scenario.goals[i].pose.y);
    c.radius = in.scenario.success.xy_tolerance;
    c.color = i == in.goal_index ? render::kColorGoalRed : render::kColorGoalBlue;
    o.circles.push_back(c);
  }
  render::Arrow estimate;
  const Pose2D p = n.EstimatedPose();
  estimate.origin = Eigen::Vector2d(p.x, p.y);
  estimate.yaw = p.yaw;
  estimate.z = 1.2;  // above the robot's head, so the chase camera sees it beside the body
  o.arrows.push_back(estimate);
  return o;
}

}  // namespace bipednav::sim
