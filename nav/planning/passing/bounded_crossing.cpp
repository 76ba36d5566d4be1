#include "nav/planning/passing/bounded_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nav/common/segment_distance.hpp"
#include "nav/planning/passing/route_samples.hpp"

namespace bipednav::planning {
namespace {

constexpr double kRouteStep = 0.05;        // m between route samples
constexpr double kSurfaceStart = 0.05;     // m beyond the mover's inflated radius where the march starts
constexpr double kOnTrack = 0.35;          // m; a mover this close to a remembered track walks on it
constexpr double kAlongTrack = 0.6;        // rad; ... and moves this close to its axis
constexpr double kSameLane = 1.0;          // m; a new track with an end this close keeps the lane there
constexpr double kWallExtent = 0.7;        // m to each side of a track's end where a wall has marks too
constexpr double kWallDepth = 0.2;         // m beyond the hit those cells may lie (an oblique or rough wall)
constexpr double kAlignedHeading = 0.2;    // rad; a smaller heading error is walked out, not turned first
constexpr double kStanding = 0.05;         // m/s; slower, the robot turns in place before it walks
constexpr double kStationAhead = 0.05;     // m; a lane point no further ahead of the robot is dropped
constexpr double kHoldRunUp = 0.3;         // m of the held route's last leg along the lane (its heading)
constexpr double kMinHoldRunUp = 0.05;     // m, that leg at least
constexpr std::size_t kHistory = 40;       // observations of a pacer's speed and radius kept
constexpr double kCrossingGap = 0.5;       // s; sightings further apart do not time a midpoint crossing
constexpr double kFarFromWall = 0.8;       // m at least from a wall for a sighting's hit on it to count (beyond
                                           // the mover's mask, 0.5 m, and the inscribed radius)
constexpr double kOnLane = 0.3;            // m beside the lane's line within which a robot may go
constexpr double kAtHold = 0.2;            // m; a robot holding this near the hold point stands (its gait's
                                           // sway reads as 0.1-0.3 m/s)

// Appends `value` to `history`, dropping the oldest beyond kHistory.
template <typename T>
void Remember(std::vector<T>& history, const T& value) {
  history.push_back(value);
  if (history.size() > kHistory) history.erase(history.begin());
}

// The median of a non-empty `history`.
double Median(const std::vector<double>& history) {
  std::vector<double> sorted = history;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  return n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

// The end of a non-empty `ends` whose wall lies at the median distance along `axis` from `origin`.
TrackEnd MedianEnd(const std::vector<TrackEnd>& ends, const Eigen::Vector2d& origin, const Eigen::Vector2d& axis) {
  std::vector<std::pair<double, std::size_t>> along;
  for (std::size_t k = 0; k < ends.size(); ++k) along.emplace_back((ends[k].wall - origin).dot(axis), k);
  std::nth_element(along.begin(), along.begin() + along.size() / 2, along.end());
  return ends[along[along.size() / 2].second];
}

// Index of the first point within `reach` of the track's segment, or −1.
long FirstWithin(const std::vector<Eigen::Vector2d>& points, const BoundedTrack& t, double reach) {
  for (std::size_t k = 0; k < points.size(); ++k)
    if (PointSegmentDistance(points[k], t.a, t.b) < reach) return static_cast<long>(k);
  return -1;
}

// Whether the obstacle hit at `hit` (marching along u) is part of a wall: lethal or inscribed
// cells (the marks of a wall seen at a slant have gaps, its inflation has none) also kWallExtent
// to both sides across u, within kWallDepth beyond the hit, or those points beyond the map. A
// standing person or a post is narrower (0.25 m + the inscribed 0.3 m < kWallExtent); a track
// ending at one is not bounded by walls. (People standing side by side, their inflation merged,
// pass for a wall. Marks to one side only were tried: in the paper's pillar field that took a
// walker's line between two rows of posts for a track between walls.)
bool IsWall(const CostGrid& grid, const Eigen::Vector2d& hit, const Eigen::Vector2d& u) {
  const Eigen::Vector2d n = LeftNormal(u);
  const auto marked_near = [&](const Eigen::Vector2d& p) {
    for (double depth = 0.0; depth <= kWallDepth + 1e-9; depth += grid.geometry.resolution) {
      const Eigen::Vector2d q = p + depth * u;
      const auto cell = grid.geometry.WorldToCell(q.x(), q.y());
      if (!cell || cost::IsLethal(grid.At(*cell))) return true;  // (beyond the map: cannot tell)
    }
    return false;
  };
  return marked_near(hit + kWallExtent * n) && marked_near(hit - kWallExtent * n);
}

// Metres from `from` along `dir` to the obstacle it meets, or none when the line leaves the grid
// or runs longer than `max_length` first. The marks of a wall seen at a slant have gaps a line
// can slip through; its inflation has none: from `start` on, the line stops at the first lethal
// or inscribed cell, and the obstacle is the first lethal cell within `inflation` + a cell beyond
// that, or `inflation` beyond it. Between `body` and `start` (the mover's own inflated marks,
// which are not a wall) only a lethal cell of a wall (IsWall) stops it: a pacer by a wall has the
// wall's marks within its own inflation, and a line started beyond them would miss that wall.
std::optional<double> MarchToObstacle(const CostGrid& grid, const Eigen::Vector2d& from, const Eigen::Vector2d& dir,
                                      double body, double start, double max_length, double inflation) {
  const double step = 0.5 * grid.geometry.resolution;
  const auto cost_at = [&](double d) -> std::optional<std::uint8_t> {
    const Eigen::Vector2d p = from + d * dir;
    const auto cell = grid.geometry.WorldToCell(p.x(), p.y());
    if (!cell) return std::nullopt;
    return grid.At(*cell);
  };
  for (double d = body; d < start && d <= max_length; d += step) {
    const auto cost = cost_at(d);
    if (!cost) return std::nullopt;
    if (*cost == cost::kLethal && IsWall(grid, from + d * dir, dir)) return d;
  }
  for (double d = start; d <= max_length; d += step) {
    const auto cost = cost_at(d);
    if (!cost) return std::nullopt;
    if (!cost::IsLethal(*cost)) continue;  // the first inscribed (or lethal) cell: a wall is near
    // The wall's face: the nearest lethal cell along the line among those within `inflation` + a
    // cell of where the line turned inscribed (what made it inscribed). The face right on the
    // line may be unseen (the mover hid it from the sensors) while its neighbours were seen.
    const double reach = inflation + grid.geometry.resolution;
    const Eigen::Vector2d p = from + d * dir;
    const Cell lo = grid.geometry.WorldToCellUnchecked(p.x() - reach, p.y() - reach);
    const Cell hi = grid.geometry.WorldToCellUnchecked(p.x() + reach, p.y() + reach);
    std::optional<double> face;
    for (int j = lo.j; j <= hi.j; ++j) {
      for (int i = lo.i; i <= hi.i; ++i) {
        if (!grid.geometry.Contains(Cell{i, j}) || grid.At(Cell{i, j}) != cost::kLethal) continue;
        const Eigen::Vector2d q(grid.geometry.CellCenterX(i), grid.geometry.CellCenterY(j));
        const double along = (q - from).dot(dir) - 0.5 * grid.geometry.resolution;  // the cell's near side
        if ((q - p).norm() <= reach && along >= d - grid.geometry.resolution && (!face || along < *face)) face = along;
      }
    }
    if (face) return std::max(d, *face);
    return d + inflation;
  }
  return std::nullopt;
}

}  // namespace

Result<void> Validate(const BoundedCrossingConfig& c) {
  if (!(c.robot_radius >= 0.0)) return MakeError("bounded_crossing: robot_radius must be >= 0");
  if (!(c.max_speed > 0.0) || !(c.accel_limit > 0.0) || !(c.turn_rate > 0.0))
    return MakeError("bounded_crossing: max_speed, accel_limit and turn_rate must be > 0");
  if (!(c.min_speed > 0.0) || !(c.max_track_length > 0.0))
    return MakeError("bounded_crossing: min_speed and max_track_length must be > 0");
  if (!(c.wall_clearance >= 0.0) || !(c.max_shift >= 0.0) || !(c.wait_gap >= 0.0) || !(c.run_up >= 0.0) ||
      !(c.go_gap >= 0.0) || !(c.turn_margin >= 0.0))
    return MakeError("bounded_crossing: wall_clearance, max_shift, wait_gap, run_up, go_gap and turn_margin must be >= 0");
  if (!(c.hysteresis_gap >= 0.0 && c.hysteresis_gap <= c.go_gap))
    return MakeError("bounded_crossing: hysteresis_gap must be in [0, go_gap]");
  if (!(c.better_gap >= 0.0) || !(c.better_within >= 0.0) || !(c.better_step > 0.0))
    return MakeError("bounded_crossing: need better_gap >= 0, better_within >= 0, better_step > 0");
  if (!(c.ramp > 0.0) || !(c.speed_margin >= 1.0) || !(c.accel_factor > 0.0 && c.accel_factor <= 1.0) || !(c.memory >= 0.0))
    return MakeError("bounded_crossing: need ramp > 0, speed_margin >= 1, accel_factor in (0, 1], memory >= 0");
  if (!(c.lookahead > 0.0) || !(c.dt > 0.0) || !(c.horizon > c.dt))
    return MakeError("bounded_crossing: need lookahead > 0, dt > 0, horizon > dt");
  return {};
}

Result<BoundedCrossing> BoundedCrossing::Create(const BoundedCrossingConfig& c) {
  if (auto valid = Validate(c); !valid) return MakeError(valid.error());
  return BoundedCrossing(c);
}

std::optional<BoundedTrack> FindBoundedTrack(const CostGrid& grid, const Mover& mover, double min_speed,
                                             double max_track_length, double inflation) {
  const double speed = mover.velocity.norm();
  if (!(speed >= min_speed) || grid.geometry.size() == 0) return std::nullopt;
  const Eigen::Vector2d u = mover.velocity / speed;
  const double start = mover.radius + inflation + kSurfaceStart;  // beyond the mover's own marks
  const double body = mover.radius + grid.geometry.resolution;     // beyond its body
  const auto ahead = MarchToObstacle(grid, mover.position, u, body, start, max_track_length, inflation);
  if (!ahead || !IsWall(grid, mover.position + *ahead * u, u)) return std::nullopt;
  const auto behind = MarchToObstacle(grid, mover.position, -u, body, start, max_track_length - *ahead, inflation);
  if (!behind || !IsWall(grid, mover.position - *behind * u, -u)) return std::nullopt;
  const double pull = mover.radius + 0.5 * grid.geometry.resolution;
  return BoundedTrack{mover.position - std::max(0.0, *behind - pull) * u, mover.position + std::max(0.0, *ahead - pull) * u,
                      mover.position - *behind * u, mover.position + *ahead * u};
}

double TurnFromExcursion(double s_out, double t_out, double s_back, double t_back, double speed, bool positive_end) {
  const double half_walk = 0.5 * speed * (t_back - t_out);
  return 0.5 * (s_out + s_back) + (positive_end ? half_walk : -half_walk);
}

Eigen::Vector2d PingPong(const BoundedTrack& track, const Eigen::Vector2d& p, bool towards_b, double speed, double t) {
  const Eigen::Vector2d ab = track.b - track.a;
  const double len = ab.norm();
  if (len < 1e-9) return track.a;
  const Eigen::Vector2d u = ab / len;
  const double x = std::clamp((p - track.a).dot(u), 0.0, len);
  // Unfolded onto a loop of length 2 len: [0, len] walking to b, [len, 2 len] walking back.
  const double phase = std::fmod((towards_b ? x : 2.0 * len - x) + speed * std::max(0.0, t), 2.0 * len);
  return track.a + (phase <= len ? phase : 2.0 * len - phase) * u;
}

RunThrough CheckRunThrough(const RobotRun& run, const PacerPrediction& pacer, const std::vector<Mover>& others,
                           double dt, double horizon) {
  RunThrough out;
  out.min_gap = std::numeric_limits<double>::infinity();
  if (run.path.empty()) return out;
  const RouteSamples path = RouteSamples::Of(run.path, kRouteStep);
  double s = 0.0, v = std::clamp(run.speed, 0.0, run.max_speed);
  std::size_t k = 0;
  for (double t = 0.0; t <= horizon; t += dt) {
    while (k + 1 < path.points.size() && path.s[k + 1] <= s) ++k;
    const Eigen::Vector2d p =
        k + 1 < path.points.size()
            ? Eigen::Vector2d(path.points[k] + std::clamp(s - path.s[k], 0.0, path.s[k + 1] - path.s[k]) * path.tangent[k])
            : path.points.back();
    const Eigen::Vector2d q = PingPong(pacer.track, pacer.position, pacer.towards_b, pacer.speed, pacer.elapsed + t);
    out.min_gap = std::min(out.min_gap, (p - q).norm() - run.radius - pacer.radius);
    for (const Mover& m : others)
      out.min_gap = std::min(out.min_gap, (p - (m.position + t * m.velocity)).norm() - run.radius - m.radius);
    if (s >= run.s_exit) {
      out.through = true;
      return out;
    }
    if (t < run.start_delay) continue;
    v = std::min(run.max_speed, v + run.accel * dt);
    s += v * dt;
  }
  return out;
}

namespace {

// Whether `m` walks on `track` (header comment: within 0.35 m of it and moving along it, within
// 0.6 rad, or too slowly to tell): the pacer, whatever the tracker calls it.
bool WalksOnTrack(const Mover& m, const BoundedTrack& track, double min_speed) {
  const double length = (track.b - track.a).norm();
  const Eigen::Vector2d axis = length > 1e-9 ? Eigen::Vector2d((track.b - track.a) / length) : Eigen::Vector2d::UnitX();
  const double along = (m.position - track.a).dot(axis);
  const double across = std::abs((m.position - track.a).dot(LeftNormal(axis)));
  if (across > kOnTrack || along < -kOnTrack || along > length + kOnTrack) return false;
  const double speed = m.velocity.norm();
  return !(speed >= min_speed && std::abs(m.velocity.dot(axis)) < speed * std::cos(kAlongTrack));
}

}  // namespace

void BoundedCrossing::TimeMidpoint(const Eigen::Vector2d& axis, double length, const Eigen::Vector2d& position,
                                   double stamp) {
  State& st = *state_;
  if (!(length > 1e-9)) return;
  const double mid = 0.5 * length, before = (st.position - st.track.a).dot(axis), now = (position - st.track.a).dot(axis);
  if ((before < mid) == (now < mid)) return;
  const State::Crossing crossing{st.seen + (stamp - st.seen) * (mid - before) / (now - before), st.track.a + mid * axis,
                                 now > before};
  // Out through the midpoint one way and back the other: an excursion to the end in between.
  if (st.midpoint && st.midpoint->towards_b != crossing.towards_b)
    (st.midpoint->towards_b ? st.excursion_b : st.excursion_a) = State::Excursion{*st.midpoint, crossing};
  st.midpoint = crossing;
}

void BoundedCrossing::Continue(const std::vector<Mover>& movers, const CostGrid& grid, double stamp) {
  const BoundedCrossingConfig& c = config_;
  State& st = *state_;
  const double length = (st.track.b - st.track.a).norm();
  const Eigen::Vector2d axis = length > 1e-9 ? Eigen::Vector2d((st.track.b - st.track.a) / length) : Eigen::Vector2d::UnitX();
  for (const Mover& m : movers) {
    if (!WalksOnTrack(m, st.track, c.min_speed)) continue;
    const double speed = m.velocity.norm();
    if (stamp - st.seen <= kCrossingGap) TimeMidpoint(axis, length, m.position, stamp);
    st.position = m.position;
    if (speed >= c.min_speed) {
      st.towards_b = m.velocity.dot(axis) > 0.0;
      Remember(st.speeds, speed);
      // Each end is the median of those found from sightings well away from it: near a wall
      // the mover's mask hides that wall's face (or the pacer did from the sensors) and the line
      // runs on through the gap; early on, a wall may not have been seen yet; a turn's leftover
      // marks end the line short.
      if (const auto t = FindBoundedTrack(grid, m, c.min_speed, c.max_track_length, c.robot_radius)) {
        const BoundedTrack found = (t->b - t->a).dot(axis) > 0.0 ? *t : BoundedTrack{t->b, t->a, t->wall_b, t->wall_a};
        if ((found.wall_a - m.position).norm() >= kFarFromWall) Remember(st.ends_a, TrackEnd{found.a, found.wall_a});
        if ((found.wall_b - m.position).norm() >= kFarFromWall) Remember(st.ends_b, TrackEnd{found.b, found.wall_b});
        const TrackEnd end_a = MedianEnd(st.ends_a, st.track.a, axis), end_b = MedianEnd(st.ends_b, st.track.a, axis);
        if ((end_b.turn - end_a.turn).norm() <= c.max_track_length) st.track = BoundedTrack{end_a.turn, end_b.turn, end_a.wall, end_b.wall};
      }
    }
    Remember(st.radii, m.body_radius);
    st.seen = stamp;
    st.id = m.id;
    break;
  }
  if (stamp - st.seen > c.memory) state_.reset();
}

void BoundedCrossing::Start(const std::vector<Eigen::Vector2d>& route_points, const std::vector<Mover>& movers,
                            const CostGrid& grid, double stamp) {
  const BoundedCrossingConfig& c = config_;
  const Mover* first = nullptr;
  BoundedTrack first_track;
  long first_k = -1;
  for (const Mover& m : movers) {
    const auto track = FindBoundedTrack(grid, m, c.min_speed, c.max_track_length, c.robot_radius);
    if (!track) continue;
    // Ahead of the robot, not at it: a track the robot is within reach of already (one it is
    // passing, seen again from its far side) is left to the other rules.
    const long k = FirstWithin(route_points, *track, c.robot_radius + m.radius + c.wait_gap);
    if (k <= 0 || (first != nullptr && k >= first_k)) continue;
    first = &m;
    first_track = *track;
    first_k = k;
  }
  if (first == nullptr) return;
  State s;
  s.track = first_track;
  s.position = first->position;
  s.towards_b = first->velocity.dot(first_track.b - first_track.a) > 0.0;
  Remember(s.speeds, first->velocity.norm());
  Remember(s.radii, first->body_radius);
  s.seen = stamp;
  s.id = first->id;
  s.ends_a = {TrackEnd{first_track.a, first_track.wall_a}};
  s.ends_b = {TrackEnd{first_track.b, first_track.wall_b}};
  s.lane_end = s.towards_b ? first_track.a : first_track.b;  // behind the mover
  if (lane_end_) {  // this crossing had a lane already
    if ((*lane_end_ - first_track.a).norm() < kSameLane) s.lane_end = first_track.a;
    if ((*lane_end_ - first_track.b).norm() < kSameLane) s.lane_end = first_track.b;
  }
  state_ = s;
}

BoundedCrossingPlan BoundedCrossing::Plan(const std::vector<Eigen::Vector2d>& route, double robot_yaw, double robot_speed,
                                          const std::vector<Mover>& movers, const CostGrid& grid, double stamp) {
  const BoundedCrossingConfig& c = config_;
  BoundedCrossingPlan out;
  out.route = route;
  if (route.size() < 2) {
    Reset();
    return out;
  }
  const RouteSamples samples = RouteSamples::Of(route, kRouteStep, c.lookahead);
  if (state_) Continue(movers, grid, stamp);
  if (!state_) Start(samples.points, movers, grid, stamp);
  if (!state_) return out;
  State& st = *state_;
  const double pacer_radius = Median(st.radii), pacer_speed = Median(st.speeds);
  const double reach = c.robot_radius + pacer_radius + c.wait_gap;
  const double leave_at = c.robot_radius + pacer_radius + c.go_gap;
  // Past the leave point (or the route no longer meets the track): the stand-off rules, whose
  // zone is wider, take over. (Dropped once past the track's reach, the robot had yielded beside
  // the track's end, where the pacer came back and walked up to it.)
  const long k_reach = FirstWithin(samples.points, st.track, std::max(reach, leave_at));
  if (k_reach < 0) {
    Reset();
    return out;
  }
  st.lane_end = (st.lane_end - st.track.a).norm() < (st.lane_end - st.track.b).norm() ? st.track.a : st.track.b;
  lane_end_ = st.lane_end;

  // The lane (header comment): through L along d, with its stations.
  const bool lane_at_a = st.lane_end == st.track.a;
  const Eigen::Vector2d towards_end = lane_at_a ? Eigen::Vector2d(st.track.a - st.track.b) : Eigen::Vector2d(st.track.b - st.track.a);
  const Eigen::Vector2d u = towards_end.norm() > 1e-9 ? Eigen::Vector2d(towards_end.normalized()) : Eigen::Vector2d::UnitY();
  const Eigen::Vector2d lane = (lane_at_a ? st.track.wall_a : st.track.wall_b) - (c.robot_radius + c.wall_clearance) * u;
  std::size_t k_meet = static_cast<std::size_t>(k_reach);
  double meet_distance = PointSegmentDistance(samples.points[k_meet], st.track.a, st.track.b);
  for (std::size_t k = k_meet; k < samples.points.size(); ++k) {
    const double distance = PointSegmentDistance(samples.points[k], st.track.a, st.track.b);
    if (distance < meet_distance) {
      k_meet = k;
      meet_distance = distance;
    }
  }
  // Straight across the track, the way the route crosses it (the route's own tangent there
  // follows the robot: from a robot standing by one wall it slants towards the goal and would
  // put the hold point into that wall's inflation).
  const Eigen::Vector2d across = LeftNormal(u);
  const Eigen::Vector2d d = samples.tangent[k_meet].dot(across) >= 0.0 ? across : Eigen::Vector2d(-across);
  const double wait_at = -reach, hold_at = wait_at - c.run_up;
  out.lateral = std::clamp((lane - samples.points[k_meet]).dot(LeftNormal(d)), -c.max_shift, c.max_shift);
  const Eigen::Vector2d lane_point = samples.points[k_meet] + out.lateral * LeftNormal(d);
  const Eigen::Vector2d robot = route.front();
  const double robot_at = (robot - lane_point).dot(d);
  const bool before_wait = robot_at < wait_at, before_hold = robot_at < hold_at;
  out.wait_s = std::abs(hold_at - robot_at);
  const Eigen::Vector2d hold = lane_point + hold_at * d;
  // Off the lane the robot first walks to the hold point: the local planner cuts the corner of a
  // run joining the lane further on, towards the pacer's track, where the go check had it walk.
  const bool on_lane = std::abs((robot - lane_point).dot(LeftNormal(d))) <= kOnLane;

  // The run through: the stations ahead of the robot, then back onto the route.
  RobotRun run;
  run.path = {robot};
  for (const double at : {hold_at, wait_at, 0.0, leave_at, leave_at + c.ramp}) {
    if (at <= robot_at + kStationAhead) continue;  // behind the robot: never walk back to it
    run.path.push_back(lane_point + at * d);
    if (at <= leave_at) run.s_exit += (run.path[run.path.size() - 1] - run.path[run.path.size() - 2]).norm();
  }
  const std::size_t lane_stations = run.path.size();
  const double rejoin = samples.s[k_meet] + leave_at + 2.0 * c.ramp;
  double vertex_s = 0.0;  // arc length of route[k]
  for (std::size_t k = 0; k < route.size(); ++k) {
    if (k > 0) vertex_s += (route[k] - route[k - 1]).norm();
    if (vertex_s >= rejoin) run.path.push_back(route[k]);
  }
  if (run.path.size() == lane_stations && (route.back() - run.path.back()).norm() > 1e-6) run.path.push_back(route.back());
  // The speed the run starts from. Going: the go's own run's speed by now (the robot is held to
  // it: out.speed_limit). Not going: the measured speed while walking up to the hold point, else
  // none (holding, the local planner commands no motion and the gait's sway reads as 0.1-0.3
  // m/s; past the hold point it walks back).
  const double accel = c.accel_factor * c.accel_limit;
  const auto go_run_speed = [&] {
    return std::min(c.max_speed, st.go_speed + accel * std::max(0.0, stamp - st.go_stamp - st.go_delay));
  };
  run.speed = st.going ? go_run_speed() : ((robot - hold).norm() < kAtHold || !before_hold ? 0.0 : robot_speed);
  const double heading = std::atan2(d.y(), d.x());
  const double turn = std::abs(std::remainder(heading - robot_yaw, 2.0 * M_PI));
  run.start_delay = robot_speed < kStanding ? std::max(0.0, turn - kAlignedHeading) / c.turn_rate : 0.0;
  run.accel = accel;
  run.max_speed = c.max_speed;
  run.radius = c.robot_radius;

  PacerPrediction pacer;
  const Eigen::Vector2d ab = st.track.b - st.track.a;
  const double len = ab.norm();
  const double cut = len > 1e-9 ? std::min(c.turn_margin, 0.25 * len) / len : 0.0;
  // Each end where the pacer was timed to turn, else (not yet timed) where it turns latest for the
  // robot: at the lane's end the track's end (it leaves later), at the far end turn_margin short
  // of the track's end (it comes back sooner).
  const auto turn_at = [&](const std::optional<State::Excursion>& excursion, const Eigen::Vector2d& fallback) {
    if (!excursion || len < 1e-9) return fallback;
    const Eigen::Vector2d axis = ab / len;
    const double at = TurnFromExcursion((excursion->out.point - st.track.a).dot(axis), excursion->out.stamp,
                                          (excursion->back.point - st.track.a).dot(axis), excursion->back.stamp,
                                          pacer_speed, excursion->out.towards_b);
    // Not nearer a wall than the pacer's radius.
    const double lo = (st.track.wall_a - st.track.a).dot(axis) + pacer_radius;
    const double hi = (st.track.wall_b - st.track.a).dot(axis) - pacer_radius;
    if (!(lo <= hi)) return fallback;
    return Eigen::Vector2d(st.track.a + std::clamp(at, lo, hi) * axis);
  };
  pacer.track = st.track;
  pacer.track.a = turn_at(st.excursion_a, lane_at_a ? st.track.a : Eigen::Vector2d(st.track.a + cut * ab));
  pacer.track.b = turn_at(st.excursion_b, lane_at_a ? Eigen::Vector2d(st.track.b - cut * ab) : st.track.b);
  pacer.position = st.position;
  pacer.towards_b = st.towards_b;
  pacer.speed = c.speed_margin * pacer_speed;
  pacer.radius = pacer_radius;
  pacer.elapsed = stamp - st.seen;
  std::vector<Mover> others;
  for (const Mover& m : movers)
    if (m.id != st.id && !WalksOnTrack(m, st.track, c.min_speed)) others.push_back(m);
  const RunThrough check = CheckRunThrough(run, pacer, others, c.dt, c.horizon);

  out.min_gap = check.min_gap;
  const double needed = st.going ? c.go_gap - c.hysteresis_gap : c.go_gap;
  const bool was_going = st.going;
  bool go = check.through && check.min_gap >= needed && (on_lane || st.going);
  // Standing at the hold point, a go waits for a clearly better one a moment later (the window
  // widens as the pacer walks away): passing behind it closer than need be is no gain.
  if (go && !st.going && run.speed == 0.0) {
    RobotRun later = run;
    for (double delay = c.better_step; delay <= c.better_within + 1e-9; delay += c.better_step) {
      later.start_delay = run.start_delay + delay;
      const RunThrough r = CheckRunThrough(later, pacer, others, c.dt, c.horizon);
      if (r.through && r.min_gap >= check.min_gap + c.better_gap) {
        go = false;
        break;
      }
    }
  }
  st.going = go || (!before_wait && st.going);
  if (st.going && !was_going) {
    st.go_stamp = stamp;
    st.go_delay = run.start_delay;
    st.go_speed = run.speed;
  }
  out.speed_limit = st.going ? go_run_speed() : c.max_speed;
  out.active = true;
  out.go = st.going;
  out.lane_heading = heading;
  out.mover_id = st.id;
  out.track = st.track;
  out.mover_radius = pacer_radius;
  out.mover_speed = pacer_speed;
  out.turn_a = pacer.track.a;
  out.turn_b = pacer.track.b;
  if (out.go) {
    out.route = std::move(run.path);
  } else if (before_hold) {
    const double leg = std::clamp((hold - robot).dot(d) - kMinHoldRunUp, kMinHoldRunUp, kHoldRunUp);
    out.route = {robot, hold - leg * d, hold};
  } else {
    out.route = {robot, hold};  // past it, not going: back to it, out of reach
  }
  return out;
}

}  // namespace bipednav::planning
