#include "nav/planning/passing/passing_decision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bipednav::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kStandingSpeed = 0.05;  // m/s; slower movers are treated as standing
constexpr double kGone = 0.05;           // s; a behind-exit time this short: the mover is clear

// Window [t1, t2] (t >= 0) during which a mover at o with velocity v is within R of point p;
// false when it never is.
bool OccupancyWindow(const Eigen::Vector2d& p, const Mover& m, double R, double* t1, double* t2) {
  const Eigen::Vector2d d = p - m.position;
  const double a = m.velocity.squaredNorm();
  const double c = d.squaredNorm() - R * R;
  if (a < 1e-12) {
    if (c > 0.0) return false;
    *t1 = 0.0;
    *t2 = kInf;
    return true;
  }
  const double b = -2.0 * d.dot(m.velocity);
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  const double hi = (-b + root) / (2.0 * a);
  if (hi < 0.0) return false;  // it was there, and has left
  *t1 = std::max(0.0, (-b - root) / (2.0 * a));
  *t2 = hi;
  return true;
}

bool IsBehindLike(PassingMode m) { return m == PassingMode::kPassBehind || m == PassingMode::kYield; }

}  // namespace

const char* ToString(PassingMode mode) {
  switch (mode) {
    case PassingMode::kClear: return "clear";
    case PassingMode::kPassFront: return "pass_front";
    case PassingMode::kPassBehind: return "pass_behind";
    case PassingMode::kYield: return "yield";
    case PassingMode::kPassSide: return "pass_side";
  }
  return "?";
}

double TimeToTravel(double distance, double v0, double v_max, double a) {
  if (distance <= 0.0) return 0.0;
  if (!(v_max > 0.0)) return kInf;
  v0 = std::clamp(v0, 0.0, v_max);
  const double t_acc = (v_max - v0) / a;
  const double d_acc = 0.5 * (v0 + v_max) * t_acc;
  if (distance <= d_acc) return (-v0 + std::sqrt(v0 * v0 + 2.0 * a * distance)) / a;
  return t_acc + (distance - d_acc) / v_max;
}

ConflictZone FindConflictZone(const std::vector<Eigen::Vector2d>& route, const Mover& mover, double R,
                              double sample_step, double lookahead) {
  ConflictZone z;
  z.t_in = kInf;
  z.t_out = -kInf;
  Eigen::Vector2d entry = Eigen::Vector2d::Zero(), exit = Eigen::Vector2d::Zero();
  double s0 = 0.0;  // arc length at the start of the segment
  for (std::size_t k = 0; k + 1 < route.size() && s0 <= lookahead; ++k) {
    const Eigen::Vector2d a = route[k], b = route[k + 1];
    const double len = (b - a).norm();
    if (len < 1e-9) continue;
    const Eigen::Vector2d dir = (b - a) / len;
    for (double u = (s0 <= 0.0 ? 0.0 : sample_step - std::fmod(s0, sample_step)); u <= len && s0 + u <= lookahead;
         u += sample_step) {
      double t1 = 0.0, t2 = 0.0;
      if (!OccupancyWindow(a + u * dir, mover, R, &t1, &t2)) continue;
      if (!z.exists) {
        z.exists = true;
        z.s_in = s0 + u;
        z.route_direction = dir;
        entry = a + u * dir;
      }
      z.s_out = s0 + u;
      exit = a + u * dir;
      z.t_in = std::min(z.t_in, t1);
      z.t_out = std::max(z.t_out, t2);
    }
    s0 += len;
  }
  if (!z.exists) z.t_in = z.t_out = 0.0;
  double t1 = 0.0, t2 = 0.0;
  z.robot_inside = z.exists && !route.empty() && OccupancyWindow(route.front(), mover, R, &t1, &t2) && t1 <= 0.0;
  constexpr double kMinChord = 0.2;  // m
  if ((exit - entry).norm() >= kMinChord) z.route_direction = (exit - entry).normalized();
  return z;
}

Result<void> Validate(const PassingConfig& c) {
  if (!(c.robot_radius >= 0.0)) return MakeError("passing: robot_radius must be >= 0");
  if (!(c.stand_off >= 0.0)) return MakeError("passing: stand_off must be >= 0");
  if (!(c.behind_gap >= 0.0 && c.behind_gap <= c.stand_off)) return MakeError("passing: behind_gap must be in [0, stand_off]");
  if (!(c.social_margin >= 0.0)) return MakeError("passing: social_margin must be >= 0");
  if (!(c.ttc_threshold > 0.0)) return MakeError("passing: ttc_threshold must be > 0");
  if (!(c.time_margin >= 0.0)) return MakeError("passing: time_margin must be >= 0");
  if (!(c.hysteresis >= 0.0 && c.hysteresis <= c.time_margin + c.ttc_threshold)) {
    return MakeError("passing: hysteresis must be in [0, time_margin + ttc_threshold]");
  }
  if (!(c.max_speed > 0.0) || !(c.accel_limit > 0.0)) return MakeError("passing: max_speed and accel_limit must be > 0");
  if (!(c.creep_speed >= 0.0 && c.creep_speed < c.max_speed)) return MakeError("passing: creep_speed must be in [0, max_speed)");
  if (!(c.longitudinal_angle >= 0.0 && c.longitudinal_angle < M_PI / 2)) {
    return MakeError("passing: longitudinal_angle must be in [0, pi/2)");
  }
  if (!(c.sample_step > 0.0) || !(c.lookahead > 0.0)) return MakeError("passing: sample_step and lookahead must be > 0");
  return {};
}

Result<PassingDecider> PassingDecider::Create(const PassingConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return PassingDecider(c);
}

double PassingDecider::BehindExitTime(const std::vector<Eigen::Vector2d>& route, const Mover& m) const {
  const ConflictZone z =
      FindConflictZone(route, m, config_.robot_radius + m.radius + config_.behind_gap, config_.sample_step, config_.lookahead);
  return z.exists ? z.t_out : 0.0;
}

MoverDecision PassingDecider::DecideOne(const std::vector<Eigen::Vector2d>& route, double robot_speed,
                                        const Mover& m) const {
  const PassingConfig& c = config_;
  MoverDecision d;
  d.id = m.id;
  d.speed_limit = c.max_speed;
  const double R = c.robot_radius + m.radius + c.stand_off;
  d.zone = FindConflictZone(route, m, R, c.sample_step, c.lookahead);
  const ConflictZone& z = d.zone;
  if (!z.exists) return d;
  const auto prev_it = last_.find(m.id);
  const PassingMode prev = prev_it == last_.end() ? PassingMode::kClear : prev_it->second;
  const double speed = m.velocity.norm();
  const double cos_along = speed > 0.0 ? std::abs(z.route_direction.dot(m.velocity)) / speed : 1.0;
  if (speed < kStandingSpeed || cos_along >= std::cos(c.longitudinal_angle)) {
    d.mode = PassingMode::kPassSide;
    return d;
  }
  const double horizon = c.ttc_threshold + (IsBehindLike(prev) ? c.hysteresis : 0.0);
  if (z.t_in > horizon) return d;  // kClear: too far ahead in time to act on
  if (z.robot_inside) {
    // The robot stands in the zone now: wait only if the mover then passes clear of it.
    const Eigen::Vector2d rel = route.front() - m.position;
    const double tc = std::max(0.0, rel.dot(m.velocity) / (speed * speed));
    const double miss = (rel - tc * m.velocity).norm() - c.robot_radius - m.radius;
    if (BehindExitTime(route, m) <= kGone) {
      d.mode = PassingMode::kPassBehind;  // it has walked clear of the route: go behind it now
    } else if (miss >= 0.1) {
      d.mode = PassingMode::kYield;
      d.speed_limit = 0.0;
    } else {
      d.mode = PassingMode::kPassFront;
    }
    return d;
  }
  const double front_need = TimeToTravel(z.s_out, robot_speed, c.max_speed, c.accel_limit) + c.time_margin;
  const double slack = prev == PassingMode::kPassFront ? -c.hysteresis : (IsBehindLike(prev) ? c.hysteresis : 0.0);
  if (front_need + slack <= z.t_in) {
    d.mode = PassingMode::kPassFront;
    return d;
  }
  const double s_in = std::max(0.0, z.s_in);
  const double t_out = BehindExitTime(route, m);
  d.speed_limit = t_out <= kGone ? c.max_speed
                                 : std::min({c.max_speed, s_in / t_out, std::sqrt(2.0 * c.accel_limit * s_in)});
  d.mode = d.speed_limit < c.creep_speed ? PassingMode::kYield : PassingMode::kPassBehind;
  if (d.mode == PassingMode::kYield) d.speed_limit = 0.0;
  return d;
}

PassingResult PassingDecider::Decide(const std::vector<Eigen::Vector2d>& route, double robot_speed,
                                     const std::vector<Mover>& movers) {
  PassingResult r;
  r.speed_limit = config_.max_speed;
  for (const Mover& m : movers) r.decisions.push_back(DecideOne(route, robot_speed, m));
  for (const MoverDecision& d : r.decisions) r.speed_limit = std::min(r.speed_limit, d.speed_limit);
  // Slowing for one mover delays the robot in front of another: re-check those at that speed.
  if (r.speed_limit < config_.max_speed) {
    const double v = std::max(r.speed_limit, config_.creep_speed);
    for (MoverDecision& d : r.decisions) {
      if (d.mode != PassingMode::kPassFront || d.zone.robot_inside) continue;
      const double need = TimeToTravel(d.zone.s_out, std::min(robot_speed, v), v, config_.accel_limit) +
                          config_.time_margin;
      if (need <= d.zone.t_in) continue;
      const Mover& m = movers[static_cast<std::size_t>(&d - r.decisions.data())];
      d.speed_limit = std::min(v, std::max(0.0, d.zone.s_in) / std::max(BehindExitTime(route, m), 1e-6));
      d.mode = d.speed_limit < config_.creep_speed ? PassingMode::kYield : PassingMode::kPassBehind;
      if (d.mode == PassingMode::kYield) d.speed_limit = 0.0;
      r.speed_limit = std::min(r.speed_limit, d.speed_limit);
    }
  }
  std::map<int, PassingMode> now;
  for (const MoverDecision& d : r.decisions) {
    now[d.id] = d.mode;
    r.yielding = r.yielding || IsBehindLike(d.mode);
  }
  last_ = std::move(now);
  return r;
}

}  // namespace bipednav::planning
