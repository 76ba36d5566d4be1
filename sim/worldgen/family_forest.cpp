// `forest`: a BARN-style obstacle course. A 10 m x 5 m walled strip; the robot starts at x = 0
// and its goal is 8 m ahead; trees (cylinders r 0.10-0.25 m, a third of them boxes 0.3-0.6 m
// with any yaw) fill x in [1, 7] at a density of 0.15 + 0.55 d per m^2 (4-21 trees), no two
// closer than the minimum gap 1.2 - 0.75 d m (1.2 m at d = 0, 0.45 m, narrower than the robot's
// 0.6 m footprint, at d = 1), none within 0.9 m of the start or the goal.
#include <cmath>
#include <string>

#include "sim/scenario/footprint.hpp"
#include "sim/worldgen/scenario_writer.hpp"
#include "sim/worldgen/world_family.hpp"
#include "sim/worldgen/world_pieces.hpp"

namespace bipednav::sim {

std::optional<DrawnWorld> DrawForest(const DrawInput& in, GeneratorRng& rng) {
  const double d = in.difficulty;
  const double length = 8.0, half_width = 2.5;
  const double density = 0.15 + 0.55 * d;  // trees per m^2 of the tree zone
  const double min_gap = 1.2 - 0.75 * d;   // m between the trees' bounding discs
  const double clear_zone = 0.9;           // m around the start and the goal

  DrawnWorld w;
  Scenario& s = w.scenario;
  s.walls = Walls{{-1.0, -half_width}, {length + 1.0, half_width}};
  s.robot.start = Pose2D{0.0, 0.0, 0.0};
  const Eigen::Vector2d goal(length, rng.Uniform(-1.0, 1.0));
  s.goals.push_back(Goal{0.0, Pose2D{goal.x(), goal.y(), 0.0}});

  const double zone_x0 = 1.0, zone_x1 = length - 1.0;
  const int wanted = static_cast<int>(std::lround(density * (zone_x1 - zone_x0) * 2.0 * half_width));
  int placed = 0;
  for (int attempt = 0; attempt < 200 * wanted && placed < wanted; ++attempt) {
    const bool box = rng.Chance(1.0 / 3.0);
    const Eigen::Vector2d xy(rng.Uniform(zone_x0, zone_x1), rng.Uniform(-half_width + 0.3, half_width - 0.3));
    const double height = rng.Uniform(1.5, 2.0);
    Obstacle o = box ? Box(xy, {rng.Uniform(0.3, 0.6), rng.Uniform(0.3, 0.6)}, height, rng.Uniform(-3.14159, 3.14159))
                     : Cylinder(xy, rng.Uniform(0.10, 0.25), height);
    if (DistanceInsideWalls(*s.walls, xy) < BoundingRadius(o)) continue;
    if ((xy - Eigen::Vector2d::Zero()).norm() - BoundingRadius(o) < clear_zone) continue;
    if ((xy - goal).norm() - BoundingRadius(o) < clear_zone) continue;
    bool spaced = true;
    for (const Obstacle& other : s.obstacles) spaced = spaced && BoundingGap(o, other) >= min_gap;
    if (!spaced) continue;
    s.obstacles.push_back(o);
    ++placed;
  }
  if (placed < wanted) return std::nullopt;
  w.summary = std::to_string(placed) + " trees (density " + FormatFixed3(density) + " per m^2), minimum gap " +
              FormatFixed3(min_gap) + " m";
  return w;
}

}  // namespace bipednav::sim
