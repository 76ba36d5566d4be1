// Structural reading of `world`: walls, obstacles and their motion (docs/scenario-format.md).
#include <cmath>
#include <string>

#include "sim/scenario/scenario_reader.hpp"

namespace bipednav::sim::detail {
namespace {

using yaml::Diagnostics;
using yaml::Field;
using yaml::MapView;

/// Tolerance (m) within which an obstacle's `xy` counts as equal to its first waypoint.
constexpr double kSamePointTolerance = 1e-9;

std::optional<Eigen::Vector2d> ReadPoint(const Field& field, Diagnostics& diag) {
  const auto v = yaml::ReadNumbers(field, 2, kWorldBound, "m (the world bound)", diag);
  if (!v) return std::nullopt;
  return Eigen::Vector2d((*v)[0], (*v)[1]);
}

void ReadWalls(const Field& field, Diagnostics& diag, Scenario& s) {
  if (!field.node.IsSequence() || field.node.size() != 2) {
    diag.Add(field.line, field.path,
             "expected [[min_x, min_y], [max_x, max_y]], got " + yaml::Describe(field.node));
    return;
  }
  const auto corners = yaml::ReadList(field, 2, diag);
  const auto lo = ReadPoint((*corners)[0], diag);
  const auto hi = ReadPoint((*corners)[1], diag);
  if (!lo || !hi) return;
  if (!((*lo).x() < (*hi).x() && (*lo).y() < (*hi).y())) {
    diag.Add(field.line, field.path,
             "min corner must be below max corner in x and y, got [" +
                 yaml::FormatNumber(lo->x()) + ", " + yaml::FormatNumber(lo->y()) + "] and [" +
                 yaml::FormatNumber(hi->x()) + ", " + yaml::FormatNumber(hi->y()) + "]");
    return;
  }
  s.walls = Walls{*lo, *hi};
}

constexpr const char* kMotionModels[] = {"waypoints", "social_force"};

std::optional<ObstacleMotion> ReadMotion(const Field& field, Diagnostics& diag) {
  const MapView map(field, {"model", "waypoints", "speed", "start", "mode"}, diag);
  if (!map.is_map()) return std::nullopt;
  ObstacleMotion m;
  bool ok = true;
  const Field model = map.Get("model");
  if (model.present()) {
    ok = yaml::ReadChoice(model, {std::begin(kMotionModels), std::end(kMotionModels)}, diag).has_value();
  }
  const Field waypoints = map.Require("waypoints");
  if (waypoints.present()) {
    const auto items = yaml::ReadList(waypoints, kMaxWaypoints, diag);
    if (items && items->empty()) {
      diag.Add(waypoints.line, waypoints.path, "needs at least one waypoint, got an empty list");
    }
    if (!items || items->empty()) ok = false;
    for (const Field& item : items.value_or(std::vector<Field>{})) {
      const auto p = ReadPoint(item, diag);
      ok = ok && p.has_value();
      if (p) m.waypoints.push_back(*p);
    }
  } else {
    ok = false;
  }
  const Field speed = map.Require("speed");
  if (speed.present()) {
    const auto v = yaml::ReadPositive(speed, kMaxSpeed, "m/s", diag);
    ok = ok && v.has_value();
    m.speed = v.value_or(0.0);
  } else {
    ok = false;
  }
  const Field start = map.Get("start");
  if (start.present()) {
    const auto v = yaml::ReadNonNegative(start, kTimeBound, "s", diag);
    ok = ok && v.has_value();
    m.start = v.value_or(0.0);
  }
  const Field mode = map.Get("mode");
  if (mode.present()) {
    const auto i = yaml::ReadChoice(mode, {"once", "loop", "pingpong"}, diag);
    ok = ok && i.has_value();
    static constexpr MotionMode kModes[] = {MotionMode::kOnce, MotionMode::kLoop,
                                            MotionMode::kPingpong};
    if (i) m.mode = kModes[*i];
  }
  if (!ok) return std::nullopt;
  return m;
}

std::optional<double> ReadOptional(const MapView& map, const char* key, double lo, double hi, const char* unit,
                                   double fallback, Diagnostics& diag) {
  const Field f = map.Get(key);
  if (!f.present()) return fallback;
  return yaml::ReadNumberIn(f, lo, hi, unit, diag);
}

std::optional<SocialForceMotion> ReadSocialForce(const Field& field, Diagnostics& diag) {
  const MapView map(field, {"model", "goal", "desired_speed", "start", "relaxation_time", "max_speed", "fluctuation"},
                    diag);
  if (!map.is_map()) return std::nullopt;
  SocialForceMotion m;
  bool ok = true;
  const Field goal = map.Require("goal");
  const auto g = goal.present() ? ReadPoint(goal, diag) : std::nullopt;
  ok = g.has_value();
  m.goal = g.value_or(Eigen::Vector2d::Zero());
  const Field speed = map.Require("desired_speed");
  const auto v = speed.present() ? yaml::ReadPositive(speed, kMaxSpeed, "m/s", diag) : std::nullopt;
  ok = ok && v.has_value();
  m.desired_speed = v.value_or(0.0);
  const auto start = ReadOptional(map, "start", 0.0, kTimeBound, "s", 0.0, diag);
  const auto tau = ReadOptional(map, "relaxation_time", 0.05, 100.0, "s", m.relaxation_time, diag);
  const auto vmax = ReadOptional(map, "max_speed", 0.0, kMaxSpeed, "m/s", 0.0, diag);
  const auto noise = ReadOptional(map, "fluctuation", 0.0, 100.0, "m/s^2", m.fluctuation, diag);
  if (!start || !tau || !vmax || !noise) return std::nullopt;
  m.start = *start;
  m.relaxation_time = *tau;
  m.max_speed = *vmax;
  m.fluctuation = *noise;
  if (m.max_speed > 0.0 && v && m.max_speed < m.desired_speed) {
    const Field f = map.Get("max_speed");
    diag.Add(f.line, f.path, "must be >= desired_speed (" + yaml::FormatNumber(m.desired_speed) + "), got " +
                                 yaml::FormatNumber(m.max_speed));
    ok = false;
  }
  if (!ok) return std::nullopt;
  return m;
}

/// The motion model named by the map's `model` key (waypoints when absent or not text).
bool IsSocialForce(const Field& field) {
  if (!field.node.IsMap()) return false;
  const YAML::Node model = field.node["model"];
  return model && model.IsScalar() && model.Scalar() == kMotionModels[1];
}

void Forbid(const MapView& map, const std::string& key, const std::string& why,
            Diagnostics& diag) {
  const Field f = map.Get(key);
  if (f.present()) diag.Add(f.line, f.path, why);
}

Obstacle ReadObstacle(const Field& field, Diagnostics& diag) {
  Obstacle o;
  const MapView map(field, {"shape", "xy", "radius", "size", "height", "yaw", "appear", "vanish",
                            "motion"},
                    diag);
  if (!map.is_map()) return o;
  const Field shape = map.Require("shape");
  std::optional<std::size_t> kind;
  if (shape.present()) kind = yaml::ReadChoice(shape, {"cylinder", "box"}, diag);
  if (kind) o.shape = *kind == 0 ? ObstacleShape::kCylinder : ObstacleShape::kBox;
  if (kind && o.shape == ObstacleShape::kCylinder) {
    const Field radius = map.Require("radius");
    if (radius.present()) o.radius = yaml::ReadPositive(radius, kWorldBound, "m", diag).value_or(0.0);
    Forbid(map, "size", "only boxes have a size (a cylinder has a radius)", diag);
    Forbid(map, "yaw", "only boxes have a yaw", diag);
  } else if (kind) {
    const Field size = map.Require("size");
    if (size.present()) {
      if (const auto v = ReadPoint(size, diag)) {
        o.size = *v;
        if (v->x() <= 0.0 || v->y() <= 0.0) {
          diag.Add(size.line, size.path, "both sides must be > 0, got [" +
                                             yaml::FormatNumber(v->x()) + ", " +
                                             yaml::FormatNumber(v->y()) + "]");
        }
      }
    }
    Forbid(map, "radius", "only cylinders have a radius (a box has a size)", diag);
    const Field yaw = map.Get("yaw");
    if (yaw.present()) o.yaw = yaml::ReadNumberIn(yaw, -kAngleBound, kAngleBound, "rad", diag).value_or(0.0);
  }
  const Field height = map.Require("height");
  if (height.present()) o.height = yaml::ReadPositive(height, kWorldBound, "m", diag).value_or(0.0);
  const Field appear = map.Get("appear");
  std::optional<double> appear_value = 0.0;
  if (appear.present()) appear_value = yaml::ReadNonNegative(appear, kTimeBound, "s", diag);
  o.appear = appear_value.value_or(0.0);
  const Field vanish = map.Get("vanish");
  if (vanish.present()) {
    if (const auto v = yaml::ReadNumberIn(vanish, -kTimeBound, kTimeBound, "s", diag)) {
      o.vanish = *v;
      if (appear_value && *v <= *appear_value) {
        diag.Add(vanish.line, vanish.path,
                 "must be > appear (" + yaml::FormatNumber(*appear_value) + "), got " +
                     yaml::FormatNumber(*v));
      }
    }
  }
  const Field motion = map.Get("motion");
  const bool social = motion.present() && IsSocialForce(motion);
  if (social) {
    o.social_force = ReadSocialForce(motion, diag);
    if (kind && o.shape != ObstacleShape::kCylinder) diag.Add(motion.line, motion.path, "a social_force pedestrian must be a cylinder");
    if (!map.Get("xy").present()) diag.Add(map.line(), map.path() + ".xy", "required key missing (a social_force pedestrian starts at xy)");
  } else if (motion.present()) {
    o.motion = ReadMotion(motion, diag);
  }
  const Field xy = map.Get("xy");
  if (xy.present()) {
    if (const auto p = ReadPoint(xy, diag)) {
      o.xy = *p;
      if (o.motion && (*p - o.motion->waypoints.front()).norm() > kSamePointTolerance) {
        const Eigen::Vector2d& w = o.motion->waypoints.front();
        diag.Add(xy.line, xy.path,
                 "must equal the first motion waypoint [" + yaml::FormatNumber(w.x()) + ", " +
                     yaml::FormatNumber(w.y()) + "] (or be omitted), got [" +
                     yaml::FormatNumber(p->x()) + ", " + yaml::FormatNumber(p->y()) + "]");
      }
    }
  } else if (o.motion) {
    o.xy = o.motion->waypoints.front();
  } else if (!motion.present()) {
    diag.Add(map.line(), xy.path, "required key missing (a static obstacle needs its position)");
  }
  return o;
}

}  // namespace

void ReadWorld(const Field& field, Diagnostics& diag, Scenario& s, SourceLines& lines) {
  if (field.node.IsNull()) return;  // `world:` with nothing: no walls, no obstacles
  const MapView world(field, {"walls", "obstacles"}, diag);
  if (!world.is_map()) return;
  const Field walls = world.Get("walls");
  lines.walls = walls.line;
  if (walls.present()) ReadWalls(walls, diag, s);
  const Field obstacles = world.Get("obstacles");
  if (!obstacles.present() || obstacles.node.IsNull()) return;  // `obstacles:` alone: none
  const auto items = yaml::ReadList(obstacles, kMaxObstacles, diag);
  if (!items) return;
  for (const Field& item : *items) s.obstacles.push_back(ReadObstacle(item, diag));
}

}  // namespace bipednav::sim::detail
