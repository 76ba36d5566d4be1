// `open`: sparse structure, what LiDAR odometry finds hardest. An open field without walls; the
// goal is 8 + 2 d m ahead (up to 1.5 m to the side). round(8 - 6 d) landmarks (8 at d = 0, 2 at
// d = 1) stand in the field x in [1, length - 1], |y| <= 3, at least 1.5 m apart: thin poles of
// radius 0.12 - 0.04 d m, and while d < 0.5 one wall-like board (1.5 m x 0.2 m) off the route.
// Nothing within 1 m of the start or the goal.
#include <cmath>
#include <string>

#include "sim/worldgen/scenario_writer.hpp"
#include "sim/worldgen/world_family.hpp"
#include "sim/worldgen/world_pieces.hpp"

namespace bipednav::sim {

std::optional<DrawnWorld> DrawOpen(const DrawInput& in, GeneratorRng& rng) {
  const double d = in.difficulty;
  const double length = 8.0 + 2.0 * d;
  const int poles = static_cast<int>(std::lround(8.0 - 6.0 * d));
  const double pole_radius = 0.12 - 0.04 * d;

  DrawnWorld w;
  Scenario& s = w.scenario;
  s.robot.start = Pose2D{0.0, 0.0, 0.0};
  const Eigen::Vector2d start(0.0, 0.0), goal(length, rng.Uniform(-1.5, 1.5));
  s.goals.push_back(Goal{0.0, Pose2D{goal.x(), goal.y(), 0.0}});

  auto fits = [&](const Obstacle& o, double spacing) {
    if ((o.xy - start).norm() - BoundingRadius(o) < 1.0 || (o.xy - goal).norm() - BoundingRadius(o) < 1.0) return false;
    for (const Obstacle& other : s.obstacles) {
      if ((o.xy - other.xy).norm() < spacing) return false;
    }
    return true;
  };
  const bool board = d < 0.5;
  if (board) {
    const double side = rng.Chance(0.5) ? 1.0 : -1.0;
    const Eigen::Vector2d xy(rng.Uniform(2.0, length - 2.0), side * rng.Uniform(2.2, 3.0));
    s.obstacles.push_back(Box(xy, {1.5, 0.2}, 1.5, rng.Uniform(-0.5, 0.5)));
  }
  int placed = 0;
  for (int tries = 0; tries < 500 && placed < poles; ++tries) {
    const Obstacle pole = Cylinder({rng.Uniform(1.0, length - 1.0), rng.Uniform(-3.0, 3.0)}, pole_radius, 2.0);
    if (!fits(pole, 1.5)) continue;
    s.obstacles.push_back(pole);
    ++placed;
  }
  if (placed < poles) return std::nullopt;
  w.summary = std::to_string(poles) + " poles (radius " + FormatFixed3(pole_radius) + " m)" +
              (board ? ", one board" : "") + ", no walls, goal " + FormatFixed3(goal.norm()) + " m away";
  return w;
}

}  // namespace bipednav::sim
