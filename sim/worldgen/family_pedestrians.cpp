// `pedestrians`: people on waypoint motion (they do not react to the robot) in a walled hall
// along x; the robot walks from x = 0 to a goal 8 m ahead. One archetype per world, cycling with
// the world's index: crossing, head_on (in a corridor), overtaking, group, doorway,
// stop_in_path. Difficulty d sets the walking speed 0.4 + 0.6 d m/s (+-10 %), the hall or
// corridor width (per archetype, narrower with d) and the density: round(2 d) further people
// pace across the hall for the whole run. Encounters are timed for a robot that reaches x at
// about 3 + x / 0.4 s, so the people meet the robot rather than miss it. People that walk out of
// the hall vanish there; the one who stops in the path stays (a blocking obstacle for the
// generator's route check). Pedestrians are cylinders r = 0.25 m, 1.7 m tall.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/worldgen/scenario_writer.hpp"
#include "sim/worldgen/world_family.hpp"
#include "sim/worldgen/world_pieces.hpp"

namespace bipednav::sim {
namespace {

constexpr double kLength = 8.0;  // m from the start to the goal

/// About when the robot reaches x (s): a little to get going, then ~0.4 m/s.
double RobotReaches(double x) { return 3.0 + x / 0.4; }

const char* const kArchetypes[] = {"crossing", "head_on", "overtaking", "group", "doorway", "stop_in_path"};

struct Hall {
  double half_width = 2.0;
  Eigen::Vector2d Side(double x, double sign, double inset) const { return {x, sign * (half_width - inset)}; }
};

double StartFor(double meet_time, double distance, double speed) { return std::max(0.0, meet_time - distance / speed); }

void Crossing(double d, double v, const Hall& h, GeneratorRng& rng, Scenario& s) {
  const int n = 1 + static_cast<int>(std::lround(2.0 * d));
  for (int k = 0; k < n; ++k) {
    const double x = 2.5 + 3.5 * (k + 0.5) / n + rng.Uniform(-0.3, 0.3);
    const double sign = rng.Chance(0.5) ? 1.0 : -1.0;
    const Eigen::Vector2d a = h.Side(x, sign, 0.4), b = h.Side(x, -sign, 0.4);
    const double start = StartFor(RobotReaches(x) + rng.Uniform(-1.5, 1.5), std::abs(a.y()), v);
    s.obstacles.push_back(Pedestrian({a, b}, v, start, true));
  }
}

void HeadOn(double d, double v, GeneratorRng& rng, Scenario& s) {
  const int n = 1 + static_cast<int>(std::lround(d));
  const double y = rng.Uniform(-0.3, 0.3);
  const Eigen::Vector2d a(kLength + 1.0, y), b(-1.0, y + rng.Uniform(-0.2, 0.2));
  const double start = StartFor(RobotReaches(4.0) + rng.Uniform(-2.0, 1.0), a.x() - 4.0, v);
  for (int k = 0; k < n; ++k) {
    Obstacle o = Pedestrian({a, b}, v, start + 2.5 * k, true);
    if (k > 0) o.appear = o.motion->start;  // followers come in later, not stacked on the first
    s.obstacles.push_back(o);
  }
}

void Overtaking(double d, GeneratorRng& rng, Scenario& s) {
  const double v = (0.7 + 0.4 * d) * rng.Uniform(0.9, 1.1);
  const Eigen::Vector2d a(-1.0, rng.Uniform(-0.4, 0.4)), b(kLength + 1.0, rng.Uniform(-0.4, 0.4));
  s.obstacles.push_back(Pedestrian({a, b}, v, rng.Uniform(1.0, 3.0), true));
}

bool Group(double d, double v, const Hall& h, GeneratorRng& rng, Scenario& s) {
  const int k = 2 + static_cast<int>(std::lround(d));
  const double spacing = 0.7;
  const double half = 0.5 * (k - 1) * spacing + 0.25;  // the group's half width
  // u = side * centre: a lane of at least 0.9 m between the group and the wall on `side`, and the
  // group 0.1 m inside the other wall.
  const double side = rng.Chance(0.5) ? 1.0 : -1.0;
  const double u_max = h.half_width - 0.9 - half;
  const double u_min = -(h.half_width - 0.1 - half);
  if (u_min > u_max) return false;
  const double center = side * rng.Uniform(u_min, u_max);
  const double gv = 0.8 * v;
  const double start = StartFor(RobotReaches(4.0) + rng.Uniform(-2.0, 1.0), kLength + 1.0 - 4.0, gv);
  for (int m = 0; m < k; ++m) {
    const double y = center + (m - 0.5 * (k - 1)) * spacing;
    const double stagger = rng.Uniform(-0.2, 0.2);
    s.obstacles.push_back(Pedestrian({{kLength + 1.0 + stagger, y}, {-1.0 + stagger, y}}, gv, start, true));
  }
  return true;
}

void Doorway(double d, double v, const Hall& h, GeneratorRng& rng, Scenario& s) {
  const double width = 1.5 - 0.4 * d;
  const double door_y = rng.Uniform(-0.6, 0.6);
  const double x = 4.0;
  s.obstacles.push_back(WallPiece({x, -h.half_width}, {x, door_y - 0.5 * width}, 0.15, 1.5));
  s.obstacles.push_back(WallPiece({x, door_y + 0.5 * width}, {x, h.half_width}, 0.15, 1.5));
  const std::vector<Eigen::Vector2d> path{{kLength + 1.0, rng.Uniform(-1.0, 1.0)},
                                          {x + 0.8, door_y},
                                          {x - 0.8, door_y},
                                          {-1.0, rng.Uniform(-1.0, 1.0)}};
  const double to_door = (path[1] - path[0]).norm() + 0.8;
  s.obstacles.push_back(Pedestrian(path, v, StartFor(RobotReaches(x) + rng.Uniform(-2.0, 0.5), to_door, v), true));
}

void StopInPath(double v, const Hall& h, GeneratorRng& rng, Scenario& s) {
  const double x = rng.Uniform(3.0, 5.5);
  const Eigen::Vector2d stop(x, rng.Uniform(-0.3, 0.3));
  const Eigen::Vector2d from = h.Side(x + rng.Uniform(-1.0, 1.0), rng.Chance(0.5) ? 1.0 : -1.0, 0.4);
  const double arrive = RobotReaches(x) - rng.Uniform(3.0, 6.0);
  s.obstacles.push_back(Pedestrian({from, stop}, v, StartFor(arrive, (stop - from).norm(), v), false));
}

}  // namespace

std::optional<DrawnWorld> DrawPedestrians(const DrawInput& in, GeneratorRng& rng) {
  const double d = in.difficulty;
  const int archetype = in.index % 6;
  const double v = (0.4 + 0.6 * d) * rng.Uniform(0.9, 1.1);
  static const double kWidth[6][2] = {{5.0, 4.0}, {3.2, 2.2}, {3.0, 2.2}, {4.5, 3.5}, {4.0, 4.0}, {3.5, 2.7}};
  Hall h;
  h.half_width = 0.5 * (kWidth[archetype][0] + (kWidth[archetype][1] - kWidth[archetype][0]) * d);

  DrawnWorld w;
  Scenario& s = w.scenario;
  s.walls = Walls{{-1.5, -h.half_width}, {kLength + 1.5, h.half_width}};
  s.robot.start = Pose2D{0.0, 0.0, 0.0};
  s.goals.push_back(Goal{0.0, Pose2D{kLength, rng.Uniform(-0.3, 0.3), 0.0}});
  switch (archetype) {
    case 0: Crossing(d, v, h, rng, s); break;
    case 1: HeadOn(d, v, rng, s); break;
    case 2: Overtaking(d, rng, s); break;
    case 3:
      if (!Group(d, v, h, rng, s)) return std::nullopt;
      break;
    case 4: Doorway(d, v, h, rng, s); break;
    default: StopInPath(v, h, rng, s); break;
  }
  const int pacing = static_cast<int>(std::lround(2.0 * d));
  for (int k = 0; k < pacing; ++k) {
    const double x = (k == 0 ? 1.8 : 6.4) + rng.Uniform(-0.3, 0.3);
    const double sign = rng.Chance(0.5) ? 1.0 : -1.0;
    s.obstacles.push_back(PacingPedestrian(h.Side(x, sign, 0.45), h.Side(x, -sign, 0.45),
                                           (0.4 + 0.2 * d) * rng.Uniform(0.9, 1.1), rng.Uniform(0.0, 4.0)));
  }
  // Every person walks inside the hall and around its walls (a 2 cm margin).
  for (const Obstacle& o : s.obstacles) {
    if (o.is_dynamic() && !PathClear(o.motion->waypoints, kPedestrianRadius + 0.02, s)) return std::nullopt;
  }
  w.summary = std::string(kArchetypes[archetype]) + ", hall " + FormatFixed3(2.0 * h.half_width) + " m wide, people at " +
              FormatFixed3(v) + " m/s, " + std::to_string(pacing) + " pacing across";
  return w;
}

}  // namespace bipednav::sim
