#include "nav/planning/passing/evasion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nav/common/cost_values.hpp"
#include "nav/common/planar_motion.hpp"

namespace bipednav::planning {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Lethal cells (walls, static obstacles) within the footprint circle centred at p.
int LethalWithin(const CostGrid* grid, const Eigen::Vector2d& p, double radius) {
  if (grid == nullptr) return 0;
  const GridGeometry& g = grid->geometry;
  const Cell lo = g.WorldToCellUnchecked(p.x() - radius, p.y() - radius);
  const Cell hi = g.WorldToCellUnchecked(p.x() + radius, p.y() + radius);
  const double half = 0.5 * g.resolution, r2 = radius * radius;
  int n = 0;
  for (int j = lo.j; j <= hi.j; ++j) {
    for (int i = lo.i; i <= hi.i; ++i) {
      const Cell cell{i, j};
      if (!g.Contains(cell) || grid->At(cell) != cost::kLethal) continue;  // beyond the map: assumed free
      // Nearest point of the cell to p.
      const double cx = g.CellCenterX(i), cy = g.CellCenterY(j);
      const double dx = std::max(0.0, std::abs(p.x() - cx) - half), dy = std::max(0.0, std::abs(p.y() - cy) - half);
      if (dx * dx + dy * dy < r2) ++n;
    }
  }
  return n;
}

double Toward(double v, double target, double dv) { return v + std::clamp(target - v, -dv, dv); }

}  // namespace

Result<void> Validate(const EvasionConfig& c) {
  if (!(c.horizon > 0.0 && c.horizon <= 30.0)) return MakeError("evasion: horizon must be in (0, 30] s");
  if (!(c.step > 0.0 && c.step <= c.horizon)) return MakeError("evasion: step must be in (0, horizon]");
  if (!(c.threat_time > 0.0)) return MakeError("evasion: threat_time must be > 0");
  if (!(c.safe_gap >= 0.0)) return MakeError("evasion: safe_gap must be >= 0");
  if (!(c.min_mover_speed > 0.0)) return MakeError("evasion: min_mover_speed must be > 0");
  if (!(c.reaction_time >= 0.0)) return MakeError("evasion: reaction_time must be >= 0");
  if (!(c.accel > 0.0)) return MakeError("evasion: accel must be > 0");
  if (!(c.accel_theta > 0.0)) return MakeError("evasion: accel_theta must be > 0");
  if (!(c.min_gain >= 0.0)) return MakeError("evasion: min_gain must be >= 0");
  if (!(c.blame_speed >= 0.0)) return MakeError("evasion: blame_speed must be >= 0");
  if (!(c.blame_gap >= c.safe_gap)) return MakeError("evasion: blame_gap must be >= safe_gap");
  if (!(c.standing_speed >= 0.0)) return MakeError("evasion: standing_speed must be >= 0");
  return {};
}

Result<Evasion> Evasion::Create(const EvasionConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return Evasion(c);
}

EvasionRollout Evasion::Rollout(const Pose2D& pose, const Twist2D& measured, const Twist2D& command,
                                const std::vector<Mover>& movers, double robot_radius, const CostGrid* costmap) const {
  const EvasionConfig& c = config_;
  EvasionRollout out;
  out.touch_time = kInfinity;
  out.contact_time = kInfinity;
  out.min_gap = kInfinity;
  Eigen::Vector2d nearest = Eigen::Vector2d::Zero();  // the nearest mover's centre at the last gap_at
  const auto gap_at = [&](const Eigen::Vector2d& p, double t) {
    double g = kInfinity;
    for (const Mover& m : movers) {
      const bool walking = m.velocity.norm() >= c.min_mover_speed;
      const Eigen::Vector2d o = walking ? Eigen::Vector2d(m.position + t * m.velocity) : m.position;
      const double gm = (p - o).norm() - robot_radius - m.radius;
      if (gm < g) {
        g = gm;
        nearest = o;
      }
    }
    return g;
  };
  Pose2D robot = pose;
  Eigen::Vector2d p(pose.x, pose.y);
  double vx = measured.vx, vy = measured.vy, wz = measured.wz;
  const int start_lethal = LethalWithin(costmap, p, robot_radius);
  // Returns false once the robot touches a mover: the rollout ends there (the straight-line
  // prediction would carry the mover through the robot).
  const auto record = [&](double t) {
    const double g = gap_at(p, t);
    out.min_gap = std::min(out.min_gap, g);
    if (g < c.safe_gap && out.contact_time == kInfinity) out.contact_time = t;
    if (g < c.blame_gap && t >= c.reaction_time) {  // near a mover, with the command in effect
      const Eigen::Vector2d to = nearest - p;
      const Eigen::Vector2d u = HeadingToWorld(robot.yaw, vx, vy);
      if (to.norm() > 1e-9) out.robot_closing = std::max(out.robot_closing, u.dot(to.normalized()));
    }
    if (g < 0.0) {
      out.touch_time = t;
      return false;
    }
    return true;
  };
  if (!record(0.0)) return out;
  const int steps = static_cast<int>(std::ceil(c.horizon / c.step - 1e-9));
  for (int k = 1; k <= steps; ++k) {
    const double t0 = (k - 1) * c.step, t = k * c.step;
    if (t0 >= c.reaction_time) {
      vx = Toward(vx, command.vx, c.accel * c.step);
      vy = Toward(vy, command.vy, c.accel * c.step);
      wz = Toward(wz, command.wz, c.accel_theta * c.step);
    }
    robot = IntegratePlanarTwist(robot, Twist2D{vx, vy, wz}, c.step);
    p = Eigen::Vector2d(robot.x, robot.y);
    if (out.valid && LethalWithin(costmap, p, robot_radius) > start_lethal) out.valid = false;
    if (!record(t)) break;
  }
  return out;
}

EvasionResult Evasion::Filter(const Pose2D& pose, const Twist2D& measured, const Twist2D& command,
                              const std::vector<Mover>& movers, const EvasionLimits& limits,
                              const CostGrid* costmap, bool evading_before) const {
  const EvasionConfig& c = config_;
  EvasionResult r;
  r.command = command;
  // Threat: a walking mover whose track reaches the robot where it stands.
  const Eigen::Vector2d p(pose.x, pose.y);
  double earliest = kInfinity;
  for (const Mover& m : movers) {
    if (m.velocity.norm() < c.min_mover_speed) continue;
    const TrackApproach a = ClosestApproach(m, p, std::min(c.threat_time, c.horizon));
    if (a.time <= 0.0) continue;  // walking away
    if (a.distance >= limits.robot_radius + m.radius + c.safe_gap) continue;
    if (a.time < earliest) {
      earliest = a.time;
      r.threat_mover = m.id;
    }
  }
  if (r.threat_mover < 0) return r;
  r.threatened = true;
  // A walking robot is stop in time's: it does not walk into people. A standing or turning one
  // (or one already escaping) is the one that gets walked into.
  if (!evading_before && std::hypot(measured.vx, measured.vy) >= c.standing_speed) return r;
  r.planned = Rollout(pose, measured, command, movers, limits.robot_radius, costmap);
  r.chosen = r.planned;
  if (r.planned.contact_time == kInfinity && r.planned.robot_closing < c.blame_speed) return r;  // it already escapes
  // Candidates over the local planner's limits.
  const double v = limits.max_vel_x, b = limits.max_vel_x_backwards, w = limits.max_vel_theta;
  const std::vector<double> vxs = {-b, -0.5 * b, 0.0, 0.25 * v, 0.5 * v, 0.75 * v, v};
  const std::vector<double> wzs = {-w, -0.5 * w, 0.0, 0.5 * w, w};
  std::vector<double> vys = {0.0};
  if (limits.max_vel_y > 0.0) vys = {-limits.max_vel_y, 0.0, limits.max_vel_y};
  const auto deviation = [&](const Twist2D& u) {
    const auto sq = [](double a, double scale) { return scale > 0.0 ? (a / scale) * (a / scale) : 0.0; };
    return sq(u.vx - command.vx, v + b) + sq(u.vy - command.vy, 2.0 * limits.max_vel_y) + sq(u.wz - command.wz, 2.0 * w);
  };
  // Better: valid, not walking into a mover (else: closing slower), later touch, later contact,
  // larger smallest gap, nearer the command.
  const auto better = [&](const EvasionRollout& a, double dev_a, const EvasionRollout& o, double dev_o) {
    if (a.valid != o.valid) return a.valid;
    const bool blameless_a = a.robot_closing < c.blame_speed, blameless_o = o.robot_closing < c.blame_speed;
    if (blameless_a != blameless_o) return blameless_a;
    if (!blameless_a && a.robot_closing != o.robot_closing) return a.robot_closing < o.robot_closing;
    if (a.touch_time != o.touch_time) return a.touch_time > o.touch_time;
    if (a.contact_time != o.contact_time) return a.contact_time > o.contact_time;
    if (a.min_gap != o.min_gap) return a.min_gap > o.min_gap;
    return dev_a < dev_o;
  };
  Twist2D best = command;
  EvasionRollout best_rollout = r.planned;
  double best_dev = 0.0;
  for (double vx : vxs) {
    for (double vy : vys) {
      for (double wz : wzs) {
        const Twist2D u{vx, vy, wz};
        const EvasionRollout ru = Rollout(pose, measured, u, movers, limits.robot_radius, costmap);
        const double dev = deviation(u);
        if (better(ru, dev, best_rollout, best_dev)) {
          best = u;
          best_rollout = ru;
          best_dev = dev;
        }
      }
    }
  }
  // An escape that walks into a mover is never taken; one that does not replaces a command that
  // does, or one that touches or comes within safe_gap of a mover sooner (by min_gain).
  const auto later = [&](double escape, double planned) {
    return std::isfinite(planned) && escape >= planned + c.min_gain;  // +infinity is later than any finite time
  };
  const bool gains = best_rollout.valid && best_rollout.robot_closing < c.blame_speed &&
                     (!r.planned.valid || r.planned.robot_closing >= c.blame_speed ||
                      later(best_rollout.touch_time, r.planned.touch_time) ||
                      later(best_rollout.contact_time, r.planned.contact_time));
  if (!gains) return r;
  r.command = best;
  r.chosen = best_rollout;
  r.evading = true;
  return r;
}

}  // namespace bipednav::planning
