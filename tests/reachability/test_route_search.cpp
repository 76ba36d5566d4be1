// Route search against analytic shortest paths and brute force: the straight line in an empty
// room, the tangent-arc-tangent path of a disc around a wall's end, blocked and too narrow
// doorways, and the guarantee that every point of a route keeps the footprint clear (checked
// every millimetre) on random forests, with a 4-connected flood fill on a finer grid as an
// independent reachability reference.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/reachability/route_search.hpp"
#include "tests/reachability/flood_fill_reference.hpp"

namespace bipednav::sim {
namespace {

constexpr double kR = 0.3;

PlacedObstacle BoxAt(double x0, double y0, double x1, double y1) {
  Obstacle o{};
  o.shape = ObstacleShape::kBox;
  o.size = {x1 - x0, y1 - y0};
  o.height = 1.0;
  return {o, {0.5 * (x0 + x1), 0.5 * (y0 + y1)}};
}

PlacedObstacle CylinderAt(double x, double y, double r) {
  Obstacle o{};
  o.shape = ObstacleShape::kCylinder;
  o.radius = r;
  o.height = 1.0;
  return {o, {x, y}};
}

/// The smallest clearance along the route, sampled every millimetre.
double MinClearanceAlong(const ClearanceField& field, const Route& route) {
  double worst = INFINITY;
  for (std::size_t i = 1; i < route.points.size(); ++i) {
    const Eigen::Vector2d a = route.points[i - 1], b = route.points[i];
    const int n = std::max(1, static_cast<int>((b - a).norm() / 0.001));
    for (int k = 0; k <= n; ++k) worst = std::min(worst, field.At(a + (b - a) * (double(k) / n)));
  }
  return worst;
}

/// Shortest path of the disc centre from `start` over a wall's top of thickness t whose near top
/// corner is `corner`, to the mirror image of `start`: tangent, arc of radius r around the
/// corner, straight across the top, arc, tangent.
double OverWallTop(const Eigen::Vector2d& start, const Eigen::Vector2d& corner, double t) {
  const Eigen::Vector2d d = corner - start;
  const double heading = std::atan2(d.y(), d.x()) + std::asin(kR / d.norm());
  return 2.0 * (std::sqrt(d.squaredNorm() - kR * kR) + kR * heading) + t;
}

TEST(RouteSearch, EmptyRoomIsTheStraightLine) {
  const ClearanceField field(Walls{{0.0, 0.0}, {10.0, 5.0}}, {});
  auto route = FindRoute(field, {1.0, 1.0}, {9.0, 4.0});
  ASSERT_TRUE(route) << route.error();
  EXPECT_NEAR(route->length_m, std::hypot(8.0, 3.0), 1e-12);
  EXPECT_EQ(route->points.size(), 2u);
}

TEST(RouteSearch, AroundAWallEndMatchesTangentArcTangent) {
  // A wall x in [-t/2, t/2] from y = -5 up to y = 1; the door above it is 2 m wide.
  const double t = 0.1;
  const ClearanceField field(Walls{{-4.0, -5.0}, {4.0, 5.0}},
                             {BoxAt(-t / 2, -5.0, t / 2, 1.0), BoxAt(-t / 2, 3.0, t / 2, 5.0)});
  const Eigen::Vector2d start(-2.0, 0.0), goal(2.0, 0.0);
  const double exact = OverWallTop(start, {-t / 2, 1.0}, t);
  auto route = FindRoute(field, start, goal);
  ASSERT_TRUE(route) << route.error();
  EXPECT_GE(route->length_m, exact - 1e-9);  // a valid route is never shorter than the shortest
  EXPECT_LE(route->length_m, exact + 0.08);  // grid and string pulling cost a few centimetres
  EXPECT_GE(MinClearanceAlong(field, *route), kR - 1e-9);
}

TEST(RouteSearch, ClosedAndTooNarrowDoorwaysHaveNoRoute) {
  const Walls room{{0.0, 0.0}, {8.0, 4.0}};
  const ClearanceField closed(room, {BoxAt(3.9, 0.0, 4.1, 4.0)});
  auto none = FindRoute(closed, {1.0, 2.0}, {7.0, 2.0});
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().find("no route"), std::string::npos) << none.error();
  // A 0.55 m doorway is narrower than the 0.6 m footprint; 0.8 m leaves room for the grid margin.
  const ClearanceField narrow(room, {BoxAt(3.9, 0.0, 4.1, 1.725), BoxAt(3.9, 2.275, 4.1, 4.0)});
  EXPECT_FALSE(FindRoute(narrow, {1.0, 2.0}, {7.0, 2.0}));
  const ClearanceField wide(room, {BoxAt(3.9, 0.0, 4.1, 1.6), BoxAt(3.9, 2.4, 4.1, 4.0)});
  auto through = FindRoute(wide, {1.0, 2.0}, {7.0, 2.0});
  ASSERT_TRUE(through) << through.error();
  EXPECT_GE(MinClearanceAlong(wide, *through), kR - 1e-9);
}

TEST(RouteSearch, AnEnclosedGoalIsNamed) {
  const ClearanceField field(Walls{{0.0, 0.0}, {8.0, 8.0}}, {BoxAt(5.0, 5.0, 7.0, 5.1), BoxAt(5.0, 6.9, 7.0, 7.0),
                                                            BoxAt(5.0, 5.0, 5.1, 7.0), BoxAt(6.9, 5.0, 7.0, 7.0)});
  auto none = FindRoute(field, {1.0, 1.0}, {6.0, 6.0});
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().find("[6, 6]"), std::string::npos) << none.error();
}

TEST(RouteSearch, RandomForestsRoutesAreClearAndAgreeWithAFloodFill) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(1.0, 9.0), y(0.0, 5.0), r(0.1, 0.5);
  const Walls room{{0.0, 0.0}, {10.0, 5.0}};
  int found = 0, blocked = 0;
  for (int world = 0; world < 40; ++world) {
    std::vector<PlacedObstacle> trees;
    for (int k = 0; k < 25; ++k) trees.push_back(CylinderAt(x(rng), y(rng), r(rng)));
    const ClearanceField field(room, trees);
    const Eigen::Vector2d start(0.4, 2.5), goal(9.6, 2.5);
    if (field.At(start) < kR + 0.05 || field.At(goal) < kR + 0.05) continue;
    auto route = FindRoute(field, start, goal);
    if (route) {
      ++found;
      EXPECT_GE(MinClearanceAlong(field, *route), kR - 1e-9) << "world " << world;
      EXPECT_GE(route->length_m, (goal - start).norm() - 1e-9);
      EXPECT_TRUE(FloodFillReaches(field, room, start, goal, kR + 0.01)) << "world " << world;
    } else {
      ++blocked;
      // Conservative by at most twice the grid's margin (2 x 3.5 cm): a way that keeps 9 cm more
      // than the footprint (flood fill centres r + 8 cm + its own 1 cm) would have been found.
      EXPECT_FALSE(FloodFillReaches(field, room, start, goal, kR + 0.09)) << "world " << world;
    }
  }
  EXPECT_GT(found, 5);
  EXPECT_GT(blocked, 2);  // the sample has blocked worlds too, so both branches are exercised
}

TEST(RouteSearch, WithoutWallsTheSearchGoesAroundALongWall) {
  const ClearanceField field(std::nullopt, {BoxAt(2.0, -3.0, 2.2, 3.0)});
  auto route = FindRoute(field, {0.0, 0.0}, {4.2, 0.0});  // the mirror image of the start
  ASSERT_TRUE(route) << route.error();
  const double exact = OverWallTop({0.0, 0.0}, {2.0, 3.0}, 0.2);
  EXPECT_GE(route->length_m, exact - 1e-9);
  EXPECT_LE(route->length_m, exact * 1.02);  // the grid's margin around two corners: within 2 %
  EXPECT_GE(MinClearanceAlong(field, *route), kR - 1e-9);
}

}  // namespace
}  // namespace bipednav::sim
