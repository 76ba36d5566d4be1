#include "sim/scenario/obstacle_motion.hpp"

#include <cmath>

namespace bipednav::sim {
namespace {

struct PathPoint {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
};

/// The path of a motion as segments k = 0..count-1 from Point(k) to Point(k + 1); loop mode adds
/// the closing segment back to the first waypoint. No allocation: StateAt runs every sim step.
class Polyline {
 public:
  explicit Polyline(const ObstacleMotion& m)
      : w_(m.waypoints), count_(w_.size() - 1 + (m.mode == MotionMode::kLoop ? 1 : 0)) {
    for (std::size_t k = 0; k < count_; ++k) total_ += Length(k);
  }
  std::size_t count() const { return count_; }
  double total() const { return total_; }
  const Eigen::Vector2d& Point(std::size_t i) const { return w_[i % w_.size()]; }
  double Length(std::size_t k) const { return (Point(k + 1) - Point(k)).norm(); }
  Eigen::Vector2d Direction(std::size_t k) const {
    return (Point(k + 1) - Point(k)) / Length(k);
  }

 private:
  const std::vector<Eigen::Vector2d>& w_;
  std::size_t count_;
  double total_ = 0.0;
};

/// Moving forwards at arc length s in [0, total): on the segment holding s (zero-length segments
/// take no time, so the first non-empty segment with s < its end wins).
PathPoint Forward(const Polyline& p, double s, double speed) {
  for (std::size_t k = 0; k < p.count(); ++k) {
    const double len = p.Length(k);
    if (len <= 0.0) continue;
    if (s < len) {
      const Eigen::Vector2d dir = p.Direction(k);
      return PathPoint{p.Point(k) + s * dir, speed * dir};
    }
    s -= len;
  }
  return PathPoint{p.Point(p.count()), Eigen::Vector2d::Zero()};  // only through rounding
}

/// Moving backwards at arc length s in (0, total]: on the segment holding the arc lengths just
/// below s (the one being traversed backwards).
PathPoint Backward(const Polyline& p, double s, double speed) {
  double end = p.total();
  for (std::size_t k = p.count(); k-- > 0;) {
    const double len = p.Length(k);
    if (len <= 0.0) continue;
    const double begin = end - len;
    if (begin < s) {
      const Eigen::Vector2d dir = p.Direction(k);
      return PathPoint{p.Point(k) + (s - begin) * dir, -speed * dir};
    }
    end = begin;
  }
  return PathPoint{p.Point(0), Eigen::Vector2d::Zero()};  // only through rounding
}

PathPoint MotionAt(const ObstacleMotion& m, double t) {
  const PathPoint rest_at_start{m.waypoints.front(), Eigen::Vector2d::Zero()};
  // Before `start` it waits; at t == start it sets off (s = 0, first segment's velocity).
  if (t < m.start || m.waypoints.size() < 2) return rest_at_start;
  const Polyline path(m);
  const double total = path.total();
  if (total <= 0.0) return rest_at_start;
  const double s = m.speed * (t - m.start);
  switch (m.mode) {
    case MotionMode::kOnce:
      if (s >= total) return PathPoint{m.waypoints.back(), Eigen::Vector2d::Zero()};
      return Forward(path, s, m.speed);
    case MotionMode::kLoop:
      return Forward(path, std::fmod(s, total), m.speed);
    case MotionMode::kPingpong: {
      const double phase = std::fmod(s, 2.0 * total);
      if (phase < total) return Forward(path, phase, m.speed);
      return Backward(path, 2.0 * total - phase, m.speed);  // the mirror of the way out
    }
  }
  return rest_at_start;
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
