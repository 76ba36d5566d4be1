#include "sim/run_record/run_scene.hpp"

#include <cmath>
#include <cstdio>

#include "sim/render/overlay_scene.hpp"
#include "sim/scenario/obstacle_motion.hpp"
#include "sim/world/world_xml.hpp"

namespace bipednav::sim {
namespace {

using record::Rgba;

Rgba Paper(const render::Rgba& c, double alpha = -1.0) { return Rgba{c[0], c[1], c[2], alpha < 0 ? c[3] : alpha}; }

constexpr Rgba kStaticObstacle{0.35, 0.55, 0.85, 0.85};
constexpr Rgba kMovingObstacle{0.85, 0.45, 0.15, 0.85};
constexpr Rgba kWall{0.75, 0.75, 0.72, 0.35};
constexpr Rgba kMover{1.0, 0.6, 0.0, 0.45};
constexpr Rgba kMoverArrow{1.0, 0.85, 0.0, 1.0};
constexpr Rgba kRobotBody{0.9, 0.9, 0.9, 0.35};
constexpr Rgba kAlternative{0.6, 0.6, 0.6, 0.8};

Eigen::Isometry3d Planar(double x, double y, double z, double yaw) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

record::SceneEntity Entity(const char* id, const char* frame, double t) {
  record::SceneEntity e;
  e.id = id;
  e.frame_id = frame;
  e.stamp = t;
  return e;
}

}  // namespace

record::SceneEntity ObstaclesEntity(const Scenario& s, const std::vector<ObstacleState>& states, double t) {
  record::SceneEntity e = Entity("obstacles", "world", t);
  for (std::size_t i = 0; i < s.obstacles.size() && i < states.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    const ObstacleState& st = states[i];
    if (!st.present) continue;
    const Rgba color = o.is_dynamic() ? kMovingObstacle : kStaticObstacle;
    if (o.shape == ObstacleShape::kCylinder) {
      e.cylinders.push_back(record::CylinderShape{Planar(st.x, st.y, 0.5 * o.height, 0.0), o.radius, o.height, color});
    } else {
      e.boxes.push_back(record::BoxShape{Planar(st.x, st.y, 0.5 * o.height, st.yaw),
                                         Eigen::Vector3d(o.size.x(), o.size.y(), o.height), color});
    }
  }
  if (s.walls) {
    const Walls& w = *s.walls;
    const double th = kWallThickness, h = kWallHeight;
    const double sx = w.max.x() - w.min.x() + 2 * th, sy = w.max.y() - w.min.y() + 2 * th;
    const double cx = 0.5 * (w.min.x() + w.max.x()), cy = 0.5 * (w.min.y() + w.max.y());
    e.boxes.push_back(record::BoxShape{Planar(w.min.x() - 0.5 * th, cy, 0.5 * h, 0), Eigen::Vector3d(th, sy, h), kWall});
    e.boxes.push_back(record::BoxShape{Planar(w.max.x() + 0.5 * th, cy, 0.5 * h, 0), Eigen::Vector3d(th, sy, h), kWall});
    e.boxes.push_back(record::BoxShape{Planar(cx, w.min.y() - 0.5 * th, 0.5 * h, 0), Eigen::Vector3d(sx, th, h), kWall});
    e.boxes.push_back(record::BoxShape{Planar(cx, w.max.y() + 0.5 * th, 0.5 * h, 0), Eigen::Vector3d(sx, th, h), kWall});
  }
  return e;
}

record::SceneEntity GoalsEntity(const Scenario& s, int goal_index, double t) {
  record::SceneEntity e = Entity("goals", "world", t);
  for (int i = 0; i < static_cast<int>(s.goals.size()); ++i) {
    const Pose2D& g = s.goals[static_cast<std::size_t>(i)].pose;
    const Rgba color = i == goal_index ? Paper(render::kColorGoalRed, 0.6) : Paper(render::kColorGoalBlue, 0.6);
    e.cylinders.push_back(record::CylinderShape{Planar(g.x, g.y, 0.01, 0.0), s.success.xy_tolerance, 0.02, color});
    e.arrows.push_back(record::ArrowShape{Planar(g.x, g.y, 0.05, g.yaw), 0.5, 0.04, color});
    e.texts.push_back(record::TextLabel{Eigen::Vector3d(g.x, g.y, 0.4), "goal " + std::to_string(i + 1), 0.25, color});
  }
  return e;
}

std::vector<record::SceneEntity> RobotEntities(double footprint_radius, double base_height, double t) {
  record::SceneEntity body = Entity("robot_body", "base_link_truth", t);
  body.frame_locked = true;
  const double top = 0.5, height = base_height + top;
  body.cylinders.push_back(record::CylinderShape{Planar(0, 0, 0.5 * top - 0.5 * base_height, 0), footprint_radius, height, kRobotBody});
  record::SceneEntity estimate = Entity("robot_estimate", "base_link", t);
  estimate.frame_locked = true;
  estimate.arrows.push_back(record::ArrowShape{Planar(0, 0, 0.3, 0), 0.6, 0.05, Paper(render::kColorOdometry)});
  return {body, estimate};
}

record::SceneEntity MoversEntity(const std::vector<perception::TrackedObstacle>& movers, double t) {
  record::SceneEntity e = Entity("tracked_movers", "odom", t);
  for (const perception::TrackedObstacle& m : movers) {
    const Eigen::Vector2d at = m.position + m.velocity * std::max(0.0, t - m.stamp);
    const double speed = m.velocity.norm();
    e.cylinders.push_back(record::CylinderShape{Planar(at.x(), at.y(), 0.6, 0.0), m.radius, 1.2, kMover});
    if (speed > 1e-3) {
      const double heading = std::atan2(m.velocity.y(), m.velocity.x());
      e.arrows.push_back(record::ArrowShape{Planar(at.x(), at.y(), 1.25, heading), speed, 0.04, kMoverArrow});
    }
    char label[48];
    std::snprintf(label, sizeof label, "#%d  %.2f m/s", m.id, speed);
    e.texts.push_back(record::TextLabel{Eigen::Vector3d(at.x(), at.y(), 1.5), label, 0.2, kMoverArrow});
  }
  return e;
}

record::SceneEntity GlobalPathEntity(const std::vector<Pose2D>& path, double t) {
  record::SceneEntity e = Entity("global_path", "odom", t);
  if (path.size() >= 2) {
    record::Polyline line;
    line.thickness = 0.05;
    line.color = Paper(render::kColorGlobalPath);
    for (const Pose2D& p : path) line.points.emplace_back(p.x, p.y, 0.02);
    e.lines.push_back(std::move(line));
  }
  return e;
}

record::SceneEntity TrajectoryEntity(const planning::TebPlan& plan, double t) {
  record::SceneEntity e = Entity("teb_trajectory", "odom", t);
  for (int k = 0; k < static_cast<int>(plan.alternatives.size()); ++k) {
    const planning::TebTrajectory& traj = plan.alternatives[static_cast<std::size_t>(k)];
    if (traj.poses.size() < 2) continue;
    const bool selected = k == plan.selected;
    record::Polyline line;
    line.thickness = selected ? 0.05 : 0.02;
    line.color = selected ? Paper(render::kColorTebTrajectory) : kAlternative;
    for (const auto& p : traj.poses) line.points.emplace_back(p.pose.x, p.pose.y, selected ? 0.04 : 0.03);
    e.lines.push_back(std::move(line));
  }
  return e;
}

}  // namespace bipednav::sim
