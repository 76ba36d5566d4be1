#include "nav/planning/passing/head_on_offset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nav/planning/passing/route_samples.hpp"

namespace bipednav::planning {
namespace {

constexpr double kSampleStep = 0.25;  // m between route samples checked for free space and shifted
constexpr double kOnLine = 0.05;      // m; a mover this close to the route: the walking convention

double Weight(double s, double s_full_end, double ramp) {
  if (s <= s_full_end) return std::min(1.0, s / ramp);
  return std::max(0.0, 1.0 - (s - s_full_end) / ramp);
}

}  // namespace

const char* ToString(PassSide side) {
  switch (side) {
    case PassSide::kNone: return "none";
    case PassSide::kLeft: return "left";
    case PassSide::kRight: return "right";
  }
  return "?";
}

RouteProjection ProjectOntoRoute(const std::vector<Eigen::Vector2d>& route, const Eigen::Vector2d& p) {
  RouteProjection best;
  double best_d = std::numeric_limits<double>::infinity();
  double s0 = 0.0;
  for (std::size_t k = 0; k + 1 < route.size(); ++k) {
    const Eigen::Vector2d a = route[k], b = route[k + 1];
    const double len = (b - a).norm();
    if (len < 1e-9) continue;
    const Eigen::Vector2d t = (b - a) / len;
    const double u = std::clamp((p - a).dot(t), 0.0, len);
    const double d = (p - (a + u * t)).norm();
    if (d < best_d) {
      best_d = d;
      best.s = s0 + u;
      best.tangent = t;
      best.lateral = (p - a).dot(LeftNormal(t));
    }
    s0 += len;
  }
  return best;
}

Result<void> Validate(const HeadOnOffsetConfig& c) {
  if (!(c.robot_radius >= 0.0) || !(c.clearance >= 0.0)) return MakeError("head_on: robot_radius and clearance must be >= 0");
  if (!(c.head_on_angle >= 0.0 && c.head_on_angle < M_PI / 2)) return MakeError("head_on: head_on_angle must be in [0, pi/2)");
  if (!(c.min_speed > 0.0)) return MakeError("head_on: min_speed must be > 0");
  if (!(c.min_ahead >= 0.0) || !(c.ramp > 0.0) || !(c.beyond >= 0.0) || !(c.wait_back_off >= 0.0) ||
      !(c.min_wait_distance > 0.0)) {
    return MakeError("head_on: min_ahead, beyond and wait_back_off must be >= 0, ramp and min_wait_distance > 0");
  }
  return {};
}

Result<HeadOnOffset> HeadOnOffset::Create(const HeadOnOffsetConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return HeadOnOffset(c);
}

HeadOnShift HeadOnOffset::Shift(const std::vector<Eigen::Vector2d>& route, const std::vector<Mover>& movers,
                                const std::function<bool(const Eigen::Vector2d&)>& is_free) {
  const HeadOnOffsetConfig& c = config_;
  HeadOnShift out;
  out.route = route;
  // The nearest head-on mover ahead.
  const Mover* target = nullptr;
  RouteProjection target_proj;
  std::map<int, PassSide> kept;
  for (const Mover& m : movers) {
    const double speed = m.velocity.norm();
    if (speed < c.min_speed) continue;
    const RouteProjection pr = ProjectOntoRoute(route, m.position);
    if (pr.s < c.min_ahead) continue;
    if (m.velocity.dot(pr.tangent) > -speed * std::cos(c.head_on_angle)) continue;
    const auto it = sides_.find(m.id);
    if (it != sides_.end()) kept[m.id] = it->second;
    if (target == nullptr || pr.s < target_proj.s) {
      target = &m;
      target_proj = pr;
    }
  }
  sides_ = std::move(kept);
  if (target == nullptr) return out;
  const double needed = c.robot_radius + target->radius + c.clearance;
  const double e = target_proj.lateral;
  if (std::abs(e) >= needed) return out;

  const RouteSamples samples = RouteSamples::Of(route, kSampleStep);
  const double full_end = target_proj.s + c.beyond;
  // The route shifted to `side` with the shift growing over `ramp` and ending (truncated) at
  // `end`; false when a shifted sample up to min(end, full_end) is not free.
  auto shifted = [&](PassSide side, double ramp, double end, std::vector<Eigen::Vector2d>* pts, double* blocked_s) {
    const double y = side == PassSide::kLeft ? e + needed : e - needed;
    pts->clear();
    for (std::size_t i = 0; i < samples.points.size() && samples.s[i] <= end + 1e-9; ++i) {
      const double w = samples.s[i] <= full_end ? std::min(1.0, samples.s[i] / ramp) : Weight(samples.s[i], full_end, c.ramp);
      const Eigen::Vector2d p = samples.points[i] + w * y * LeftNormal(samples.tangent[i]);
      if (samples.s[i] <= full_end && w > 0.0 && !is_free(p)) {
        *blocked_s = samples.s[i];
        return false;
      }
      pts->push_back(p);
    }
    return true;
  };
  PassSide first = e > kOnLine ? PassSide::kRight : (e < -kOnLine ? PassSide::kLeft : PassSide::kRight);
  const auto it = sides_.find(target->id);
  if (it != sides_.end()) first = it->second;
  const PassSide second = first == PassSide::kLeft ? PassSide::kRight : PassSide::kLeft;
  const auto accept = [&](PassSide side, std::vector<Eigen::Vector2d>& pts, bool wait) {
    out.mover_id = target->id;
    out.side = side;
    out.wait = wait;
    out.lateral = side == PassSide::kLeft ? e + needed : e - needed;
    out.mover_s = target_proj.s;
    out.route = std::move(pts);
    sides_[target->id] = side;
    return out;
  };
  std::vector<Eigen::Vector2d> pts;
  const double inf = std::numeric_limits<double>::infinity();
  double blocked[2] = {inf, inf};
  const PassSide order[2] = {first, second};
  for (int k = 0; k < 2; ++k) {
    if (shifted(order[k], c.ramp, inf, &pts, &blocked[k])) return accept(order[k], pts, false);
  }
  // Neither side is free all the way past the mover (a doorway, a narrowing): step aside before
  // the narrow part and wait there, on the first side that has room for it.
  for (int k = 0; k < 2; ++k) {
    const double end = blocked[k] - c.wait_back_off;
    if (!(end >= c.min_wait_distance)) continue;
    double ignored = inf;
    if (shifted(order[k], std::min(c.ramp, end), end, &pts, &ignored)) return accept(order[k], pts, true);
  }
  return out;
}

}  // namespace bipednav::planning
