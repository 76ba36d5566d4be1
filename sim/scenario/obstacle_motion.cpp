#include "sim/scenario/obstacle_motion.hpp"

#include <cmath>
#include <vector>

namespace bipednav::sim {
namespace {

struct PathPoint {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
};

/// Position and velocity at arc length s in [0, total) along the segments points[i]->points[i+1];
/// `lengths` are the segment lengths.
PathPoint Locate(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& lengths,
                 double s, double speed) {
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    if (lengths[i] <= 0.0) continue;
    if (s < lengths[i]) {
      const Eigen::Vector2d dir = (points[i + 1] - points[i]) / lengths[i];
      return PathPoint{points[i] + s * dir, speed * dir};
    }
    s -= lengths[i];
  }
  return PathPoint{points.back(), Eigen::Vector2d::Zero()};  // only reached through rounding
}

PathPoint MotionAt(const ObstacleMotion& m, double t) {
  const Eigen::Vector2d& first = m.waypoints.front();
  // Before `start` it waits; at t == start it sets off (s = 0, first segment's velocity).
  if (t < m.start || m.waypoints.size() < 2) return PathPoint{first, Eigen::Vector2d::Zero()};
  std::vector<Eigen::Vector2d> points = m.waypoints;
  if (m.mode == MotionMode::kLoop) points.push_back(first);
  std::vector<double> lengths;
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    lengths.push_back((points[i + 1] - points[i]).norm());
    total += lengths.back();
  }
  if (total <= 0.0) return PathPoint{first, Eigen::Vector2d::Zero()};
  const double s = m.speed * (t - m.start);
  switch (m.mode) {
    case MotionMode::kOnce:
      if (s >= total) return PathPoint{points.back(), Eigen::Vector2d::Zero()};
      return Locate(points, lengths, s, m.speed);
    case MotionMode::kLoop:
      return Locate(points, lengths, std::fmod(s, total), m.speed);
    case MotionMode::kPingpong: {
      const double phase = std::fmod(s, 2.0 * total);
      if (phase < total) return Locate(points, lengths, phase, m.speed);
      // Coming back: at forward arc length `back` = 2L - phase, velocity reversed, on the
      // segment holding the arc lengths just below `back` (the one being traversed backwards).
      const double back = 2.0 * total - phase;  // in (0, L]
      std::size_t i = lengths.size();
      double end = total;
      while (i > 0 && (lengths[i - 1] <= 0.0 || end - lengths[i - 1] >= back)) {
        end -= lengths[i - 1];
        --i;
      }
      if (i == 0) return PathPoint{first, Eigen::Vector2d::Zero()};  // rounding only
      const Eigen::Vector2d dir = (points[i] - points[i - 1]) / lengths[i - 1];
      const double into = back - (end - lengths[i - 1]);  // arc length from points[i-1]
      return PathPoint{points[i - 1] + into * dir, -m.speed * dir};
    }
  }
  return PathPoint{first, Eigen::Vector2d::Zero()};
}

}  // namespace

ObstacleState StateAt(const Obstacle& obstacle, double t) {
  ObstacleState state;
  state.present = obstacle.appear <= t && t < obstacle.vanish;
  state.yaw = obstacle.yaw;
  PathPoint p{obstacle.xy, Eigen::Vector2d::Zero()};
  if (obstacle.motion && !obstacle.motion->waypoints.empty()) p = MotionAt(*obstacle.motion, t);
  state.x = p.position.x();
  state.y = p.position.y();
  state.vx = p.velocity.x();
  state.vy = p.velocity.y();
  return state;
}

}  // namespace bipednav::sim
