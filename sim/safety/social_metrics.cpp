#include "sim/safety/social_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "sim/scenario/obstacle_geometry.hpp"

namespace bipednav::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFaultClosingSpeed = 0.02;  // m/s

// Nearest point of obstacle `o` (state s) to p.
Eigen::Vector2d NearestPoint(const Obstacle& o, const ObstacleState& s, const Eigen::Vector2d& p) {
  const Eigen::Vector2d c(s.x, s.y);
  if (o.shape == ObstacleShape::kCylinder) {
    const Eigen::Vector2d d = p - c;
    return d.norm() > 1e-12 ? Eigen::Vector2d(c + o.radius * d.normalized()) : c;
  }
  return NearestPointOfBox(o, s, p);
}

}  // namespace

double TimeToCollision(const Eigen::Vector2d& dp, const Eigen::Vector2d& dv, double radius) {
  const double c = dp.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double a = dv.squaredNorm();
  const double b = 2.0 * dp.dot(dv);
  if (a < 1e-12 || b >= 0.0) return kInf;  // not closing
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return kInf;             // closest approach beyond the radius
  return (-b - std::sqrt(disc)) / (2.0 * a);
}

Fault ContactFault(const Scenario& scenario, const std::vector<ObstacleState>& states, const Eigen::Vector2d& robot,
                   const Eigen::Vector2d& velocity) {
  double best = kInf;
  Eigen::Vector2d towards = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < scenario.obstacles.size() && i < states.size(); ++i) {
    if (!states[i].present) continue;
    const Eigen::Vector2d q = NearestPoint(scenario.obstacles[i], states[i], robot);
    const double d = (q - robot).norm();
    if (d < best) {
      best = d;
      // Centre direction when the robot's centre is inside the footprint of the obstacle.
      towards = d > 1e-9 ? Eigen::Vector2d((q - robot) / d)
                         : Eigen::Vector2d(Eigen::Vector2d(states[i].x, states[i].y) - robot).normalized();
    }
  }
  if (scenario.walls) {
    const Walls& w = *scenario.walls;
    const std::pair<double, Eigen::Vector2d> edges[] = {{robot.x() - w.min.x(), {-1.0, 0.0}},
                                                        {w.max.x() - robot.x(), {1.0, 0.0}},
                                                        {robot.y() - w.min.y(), {0.0, -1.0}},
                                                        {w.max.y() - robot.y(), {0.0, 1.0}}};
    for (const auto& [d, n] : edges) {
      if (d < best) {
        best = d;
        towards = n;
      }
    }
  }
  return velocity.dot(towards) >= kFaultClosingSpeed ? Fault::kRobot : Fault::kObstacle;
}

SocialMetricsMonitor::SocialMetricsMonitor(const Scenario& scenario, double robot_radius)
    : scenario_(scenario), robot_radius_(robot_radius) {
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    if (!scenario.obstacles[i].is_dynamic()) continue;
    pedestrians_.push_back(i);
    radius_.push_back(PlanarRadius(scenario.obstacles[i]));
  }
  metrics_.count = static_cast<int>(pedestrians_.size());
}

void SocialMetricsMonitor::Sample(double dt, const Eigen::Vector2d& robot, const Eigen::Vector2d& velocity,
                                  const std::vector<ObstacleState>& states) {
  if (velocity.norm() < kStoppedSpeed) metrics_.time_stopped_s += dt;
  double nearest = kInf;
  for (std::size_t k = 0; k < pedestrians_.size(); ++k) {
    const ObstacleState& s = states[pedestrians_[k]];
    if (!s.present) continue;
    const Eigen::Vector2d dp = Eigen::Vector2d(s.x, s.y) - robot;
    const double reach = robot_radius_ + radius_[k];
    nearest = std::min(nearest, dp.norm() - reach);
    metrics_.min_time_to_collision_s = std::min(
        metrics_.min_time_to_collision_s, TimeToCollision(dp, Eigen::Vector2d(s.vx, s.vy) - velocity, reach));
  }
  metrics_.min_distance_m = std::min(metrics_.min_distance_m, nearest);
  if (nearest < kIntimateSpace) metrics_.time_in_intimate_space_s += dt;
  if (nearest < kPersonalSpace) metrics_.time_in_personal_space_s += dt;
}

}  // namespace bipednav::sim
