// `rooms`: a grid of rooms joined by doorways, maze-like at high difficulty. Rooms are 2.8 m x
// 2.5 m cells in a walled area: 1 x 2 rooms for d < 1/3, 2 x 2 for d < 2/3, 2 x 3 above. The
// doorways form a random spanning tree of the rooms (depth-first maze from the start room), and
// every other wall gets a doorway too with probability 0.5 (1 - d), so easy worlds have loops
// and hard ones a single way through. Doorways are 1.4 - 0.45 d m wide (0.95 m at d = 1) at a
// random place along their wall; interior walls are 0.15 m thick. The robot starts in the corner
// room; the goal is in the room farthest from it through the doorways. From d = 0.4 on, rooms
// hold up to round(2 d) boxes of furniture (0.3-0.7 m), away from doorways, start and goal.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/worldgen/scenario_writer.hpp"
#include "sim/worldgen/world_family.hpp"
#include "sim/worldgen/world_pieces.hpp"

namespace bipednav::sim {
namespace {

constexpr double kCellX = 2.8, kCellY = 2.5, kWallThickness = 0.15, kWallHeight = 1.5;

struct Grid {
  int rows = 1, cols = 2;
  int Cell(int r, int c) const { return r * cols + c; }
  int Row(int cell) const { return cell / cols; }
  int Col(int cell) const { return cell % cols; }
  Eigen::Vector2d Center(int cell) const { return {(Col(cell) + 0.5) * kCellX, (Row(cell) + 0.5) * kCellY}; }
};

/// The wall between two adjacent cells a < b and whether it has a doorway.
struct Wall {
  int a = 0, b = 0;
  bool door = false;
  Eigen::Vector2d door_center = Eigen::Vector2d::Zero();
};

std::vector<Wall> InteriorWalls(const Grid& g) {
  std::vector<Wall> walls;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      if (c + 1 < g.cols) walls.push_back({g.Cell(r, c), g.Cell(r, c + 1)});
      if (r + 1 < g.rows) walls.push_back({g.Cell(r, c), g.Cell(r + 1, c)});
    }
  }
  return walls;
}

/// Marks the walls of a depth-first spanning tree from cell 0 (random neighbour order).
void CarveMaze(const Grid& g, std::vector<Wall>& walls, GeneratorRng& rng) {
  std::vector<bool> seen(g.rows * g.cols, false);
  std::vector<int> stack{0};
  seen[0] = true;
  while (!stack.empty()) {
    const int cell = stack.back();
    std::vector<std::size_t> options;
    for (std::size_t k = 0; k < walls.size(); ++k) {
      const int other = walls[k].a == cell ? walls[k].b : walls[k].b == cell ? walls[k].a : -1;
      if (other >= 0 && !seen[other]) options.push_back(k);
    }
    if (options.empty()) {
      stack.pop_back();
      continue;
    }
    Wall& w = walls[options[rng.Int(0, static_cast<int>(options.size()) - 1)]];
    w.door = true;
    const int next = w.a == cell ? w.b : w.a;
    seen[next] = true;
    stack.push_back(next);
  }
}

/// Hops from cell 0 to every cell through doorways (breadth first).
std::vector<int> Hops(const Grid& g, const std::vector<Wall>& walls) {
  std::vector<int> hops(g.rows * g.cols, -1);
  std::vector<int> queue{0};
  hops[0] = 0;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    for (const Wall& w : walls) {
      if (!w.door) continue;
      const int other = w.a == queue[q] ? w.b : w.b == queue[q] ? w.a : -1;
      if (other >= 0 && hops[other] < 0) {
        hops[other] = hops[queue[q]] + 1;
        queue.push_back(other);
      }
    }
  }
  return hops;
}

/// The wall's pieces as boxes, leaving the doorway open.
void AddWallPieces(const Grid& g, Wall& w, double door_width, GeneratorRng& rng, std::vector<Obstacle>& out) {
  const bool vertical = g.Row(w.a) == g.Row(w.b);  // between columns: a wall along y
  const Eigen::Vector2d ca = g.Center(w.a), cb = g.Center(w.b);
  const Eigen::Vector2d mid = 0.5 * (ca + cb);
  const double half = 0.5 * (vertical ? kCellY : kCellX);
  const Eigen::Vector2d along = vertical ? Eigen::Vector2d(0.0, 1.0) : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d lo = mid - half * along, hi = mid + half * along;
  if (!w.door) {
    out.push_back(WallPiece(lo, hi, kWallThickness, kWallHeight));
    return;
  }
  const double slack = half - 0.3 - 0.5 * door_width;
  const double offset = rng.Uniform(-slack, slack);
  w.door_center = mid + offset * along;
  out.push_back(WallPiece(lo, w.door_center - 0.5 * door_width * along, kWallThickness, kWallHeight));
  out.push_back(WallPiece(w.door_center + 0.5 * door_width * along, hi, kWallThickness, kWallHeight));
}

}  // namespace

std::optional<DrawnWorld> DrawRooms(const DrawInput& in, GeneratorRng& rng) {
  const double d = in.difficulty;
  Grid g;
  if (d >= 2.0 / 3.0) {
    g.rows = 2, g.cols = 3;
  } else if (d >= 1.0 / 3.0) {
    g.rows = 2, g.cols = 2;
  }
  const double door_width = 1.4 - 0.45 * d;
  std::vector<Wall> walls = InteriorWalls(g);
  CarveMaze(g, walls, rng);
  for (Wall& w : walls) {
    if (!w.door && rng.Chance(0.5 * (1.0 - d))) w.door = true;
  }
  const std::vector<int> hops = Hops(g, walls);
  int goal_cell = 0;
  for (int c = 1; c < g.rows * g.cols; ++c) {
    const bool farther = hops[c] > hops[goal_cell] ||
                         (hops[c] == hops[goal_cell] && g.Center(c).norm() > g.Center(goal_cell).norm());
    if (farther) goal_cell = c;
  }

  DrawnWorld w;
  Scenario& s = w.scenario;
  s.walls = Walls{{0.0, 0.0}, {g.cols * kCellX, g.rows * kCellY}};
  const Eigen::Vector2d start = g.Center(0) + Eigen::Vector2d(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3));
  const Eigen::Vector2d goal = g.Center(goal_cell) + Eigen::Vector2d(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3));
  s.robot.start = Pose2D{start.x(), start.y(), 0.0};
  s.goals.push_back(Goal{0.0, Pose2D{goal.x(), goal.y(), 0.0}});
  int doors = 0;
  for (Wall& wall : walls) {
    AddWallPieces(g, wall, door_width, rng, s.obstacles);
    doors += wall.door ? 1 : 0;
  }

  int furniture = 0;
  const int per_room = d >= 0.4 ? static_cast<int>(std::lround(2.0 * d)) : 0;
  for (int cell = 0; cell < g.rows * g.cols && per_room > 0; ++cell) {
    const int wanted = rng.Int(0, per_room);
    for (int k = 0, tries = 0; k < wanted && tries < 100; ++tries) {
      const Eigen::Vector2d c = g.Center(cell);
      const Eigen::Vector2d xy = c + Eigen::Vector2d(rng.Uniform(-0.6, 0.6) * kCellX * 0.5, rng.Uniform(-0.6, 0.6) * kCellY * 0.5);
      const Obstacle box = Box(xy, {rng.Uniform(0.3, 0.7), rng.Uniform(0.3, 0.7)}, rng.Uniform(0.5, 1.0), 0.0);
      bool ok = (xy - start).norm() - BoundingRadius(box) > 1.0 && (xy - goal).norm() - BoundingRadius(box) > 1.0;
      for (const Wall& wall : walls) {
        ok = ok && !(wall.door && (xy - wall.door_center).norm() - BoundingRadius(box) < 1.0);
      }
      if (!ok) continue;
      s.obstacles.push_back(box);
      ++k;
      ++furniture;
    }
  }
  w.summary = std::to_string(g.rows) + " x " + std::to_string(g.cols) + " rooms, " + std::to_string(doors) +
              " doorways " + FormatFixed3(door_width) + " m wide, " + std::to_string(furniture) +
              " pieces of furniture, goal " + std::to_string(hops[goal_cell]) + " rooms away";
  return w;
}

}  // namespace bipednav::sim
