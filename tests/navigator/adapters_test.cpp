// The adapters of nav/navigator against independent truth: CostmapFreeSpace against a brute-force
// point-to-segment distance from every blocking cell; the D* Lite adapter's path against the
// straight line of an empty map and its statuses passed on unfolded; the TEB adapter's inputs
// taken from the PlanningInputs of the call and timed once per call.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav/common/cost_values.hpp"
#include "nav/navigator/costmap_free_space.hpp"
#include "nav/navigator/dstar_global_planner.hpp"
#include "nav/navigator/navigator_config.hpp"
#include "nav/navigator/teb_local_planner.hpp"

namespace bipednav::nav {
namespace {

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double u = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

// Smallest distance from the segment to the centre of any cell that blocks the footprint (lethal
// or never observed), by brute force over the whole grid.
double BlockingDistance(const CostGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  double best = std::numeric_limits<double>::infinity();
  const GridGeometry& g = grid.geometry;
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) {
      const std::uint8_t v = grid.At(Cell{i, j});
      if (v != cost::kLethal && v != cost::kNoInformation) continue;
      best = std::min(best, SegmentDistance(Eigen::Vector2d(g.CellCenterX(i), g.CellCenterY(j)), a, b));
    }
  }
  return best;
}

TEST(CostmapFreeSpace, AgreesWithBruteForceDistanceAwayFromTheBoundary) {
  const GridGeometry g{0.05, -3.0, -3.0, 120, 120};
  CostGrid grid(g, cost::kFree);
  std::mt19937_64 rng(18);
  std::uniform_int_distribution<int> cell(10, 109);
  for (int k = 0; k < 25; ++k) grid.At(Cell{cell(rng), cell(rng)}) = k % 5 == 0 ? cost::kNoInformation : cost::kLethal;
  for (int k = 0; k < 15; ++k) grid.At(Cell{cell(rng), cell(rng)}) = cost::kInscribed;  // free for the footprint
  const double footprint = 0.3, radius = footprint - g.resolution;  // the oracle's shrunk circle
  CostmapFreeSpace oracle(footprint);
  PlanningInputs world;
  world.local_costmap = &grid;
  std::uniform_real_distribution<double> xy(-2.0, 2.0), yaw(-M_PI, M_PI);
  int free_cases = 0, blocked_cases = 0;
  for (int k = 0; k < 400; ++k) {
    const Pose2D pose{xy(rng), xy(rng), yaw(rng)};
    const double distance = 0.3;
    const Eigen::Vector2d from(pose.x, pose.y);
    const Eigen::Vector2d to = from - distance * Eigen::Vector2d(std::cos(pose.yaw), std::sin(pose.yaw));
    const double d = BlockingDistance(grid, from, to);
    // Half-cell sampling along the line and cell-centre lattice: 2 cm either side is undecided.
    if (d > radius + 0.02) {
      EXPECT_TRUE(oracle.IsFreeBehind(pose, distance, world)) << k;
      EXPECT_TRUE(oracle.IsSegmentFree(from, to, world)) << k;
      ++free_cases;
    } else if (BlockingDistance(grid, to, to) < radius - 0.02) {
      // Blocked at the far end, which both queries check.
      EXPECT_FALSE(oracle.IsFreeBehind(pose, distance, world)) << k;
      EXPECT_FALSE(oracle.IsSegmentFree(from, to, world)) << k;
      ++blocked_cases;
    }
  }
  EXPECT_GT(free_cases, 100);
  EXPECT_GT(blocked_cases, 5);
}

TEST(CostmapFreeSpace, StartIsCheckedOnlyBySegmentAndOutsideOrNoMapIsNotFree) {
  const GridGeometry g{0.05, 0.0, 0.0, 60, 60};  // 3 m x 3 m
  CostGrid grid(g, cost::kFree);
  grid.At(g.WorldToCellUnchecked(1.0, 1.0)) = cost::kLethal;  // under the robot
  CostmapFreeSpace oracle(0.3);
  PlanningInputs world;
  world.local_costmap = &grid;
  // Robot at (1.0, 1.0) facing +x, backing off towards -x: the lethal cell leaves the shrunk
  // circle (0.25 m) after 0.25 m, so 1.0 m back the far end is free; the start is not.
  const Pose2D robot{1.0, 1.0, 0.0};
  EXPECT_FALSE(oracle.IsFreeBehind(robot, 0.2, world));
  const Pose2D moved{1.6, 1.0, 0.0};  // 0.6 m away, backing 0.3 m keeps 0.3 m > 0.25 m clear
  EXPECT_TRUE(oracle.IsFreeBehind(moved, 0.3, world));
  EXPECT_FALSE(oracle.IsSegmentFree({1.0, 1.0}, {1.6, 1.0}, world));
  EXPECT_TRUE(oracle.IsSegmentFree({1.6, 1.0}, {2.0, 1.0}, world));
  EXPECT_FALSE(oracle.IsSegmentFree({2.0, 1.0}, {2.9, 1.0}, world));  // circle leaves the map
  EXPECT_FALSE(oracle.IsFreeBehind(moved, 0.3, PlanningInputs{}));   // no map: not free
  EXPECT_FALSE(oracle.IsFreeBehind(moved, NAN, world));
}

CostGrid EmptyGlobalMap() { return CostGrid(GridGeometry{0.1, -5.0, -5.0, 100, 100}, cost::kFree); }

std::shared_ptr<DStarGlobalPlanner> MakeDStar() {
  return DStarGlobalPlanner::Create(planning::DStarLiteConfig{}, planning::PathSmootherConfig{}).value();
}

TEST(DStarGlobalPlanner, EmptyMapGivesTheStraightLineWithYawsAlongIt) {
  auto planner = MakeDStar();
  const CostGrid map = EmptyGlobalMap();
  MapChange all;
  all.geometry_changed = true;
  planner->OnMapUpdate(map, all);
  const Pose2D goal{3.3, 1.7, 0.4};
  planner->SetGoal(goal);
  StageTimings timings;
  PlanningInputs world;
  world.timings = &timings;
  const Pose2D start{-1.23, -0.77, 2.0};
  const GlobalPlan plan = planner->Plan(start, world);
  ASSERT_EQ(plan.status, PlanStatus::kOk);
  ASSERT_GE(plan.path.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.path.front().x, start.x);
  EXPECT_DOUBLE_EQ(plan.path.front().y, start.y);
  EXPECT_DOUBLE_EQ(plan.path.back().x, goal.x);
  EXPECT_DOUBLE_EQ(plan.path.back().y, goal.y);
  EXPECT_DOUBLE_EQ(plan.path.back().yaw, goal.yaw);
  // Every pose lies on the straight line start -> goal (the smoother shortcuts an empty map).
  const Eigen::Vector2d a(start.x, start.y), b(goal.x, goal.y);
  const double line_yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
  for (std::size_t i = 0; i < plan.path.size(); ++i) {
    EXPECT_LT(SegmentDistance(Eigen::Vector2d(plan.path[i].x, plan.path[i].y), a, b), 1e-9) << i;
    if (i + 1 < plan.path.size()) {
      EXPECT_NEAR(AngleDiff(plan.path[i].yaw, line_yaw), 0.0, 1e-9) << i;
    }
  }
  ASSERT_EQ(timings.size(), 1u);
  EXPECT_EQ(timings[0].stage, "global_planner");
}

TEST(DStarGlobalPlanner, StatusesArePassedOnUnfolded) {
  auto planner = MakeDStar();
  const PlanningInputs world;
  EXPECT_EQ(planner->Plan(Pose2D{}, world).status, PlanStatus::kNoMap);
  const CostGrid map = EmptyGlobalMap();
  MapChange all;
  all.geometry_changed = true;
  planner->OnMapUpdate(map, all);
  EXPECT_EQ(planner->Plan(Pose2D{}, world).status, PlanStatus::kNoGoal);
  planner->SetGoal(Pose2D{2.0, 0.0, 0.0});
  EXPECT_EQ(planner->Plan(Pose2D{-9.0, 0.0, 0.0}, world).status, PlanStatus::kStartOutsideMap);
  // A wall across the whole map: no path.
  CostGrid walled = map;
  for (int j = 0; j < map.geometry.height; ++j) walled.At(Cell{55, j}) = cost::kLethal;
  MapChange wall;
  for (int j = 0; j < map.geometry.height; ++j) wall.changed_cells.push_back(Cell{55, j});
  planner->OnMapUpdate(walled, wall);
  EXPECT_EQ(planner->Plan(Pose2D{0.0, 0.0, 0.0}, world).status, PlanStatus::kNoPath);
}

TEST(TebLocalPlanner, PlansOnTheCallsInputsAndTimesEachCall) {
  auto planner = TebLocalPlanner::Create(planning::TebConfig{}, planning::CostGridObstacleConfig{},
                                         TimeAwarePassingConfig{})
                     .value();
  CostGrid local(GridGeometry{0.05, -3.0, -3.0, 120, 120}, cost::kFree);
  StageTimings timings;
  PlanningInputs world;
  world.local_costmap = &local;
  world.timings = &timings;
  const std::vector<Pose2D> path{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}};
  const LocalPlan free_run = planner->Compute(Pose2D{}, Twist2D{}, path, path.back(), world);
  ASSERT_EQ(free_run.status, LocalPlanStatus::kOk);
  EXPECT_GT(free_run.command.vx, 0.0);  // along the path, towards +x
  ASSERT_EQ(timings.size(), 1u);
  EXPECT_EQ(timings[0].stage, "local_planner");
  // A pedestrian standing on the path 0.6 m ahead, given only in this call's inputs: the planner
  // sees it (passing decision over one mover) without any setter.
  world.movers.push_back(planning::Mover{7, Eigen::Vector2d(0.6, 0.0), Eigen::Vector2d::Zero(), 0.25, 0.25});
  planner->Compute(Pose2D{}, Twist2D{}, path, path.back(), world);
  ASSERT_EQ(planner->last_passing().decisions.size(), 1u);
  EXPECT_EQ(planner->last_passing().decisions[0].id, 7);
  EXPECT_EQ(timings.size(), 2u);
  world.movers.clear();
  planner->Compute(Pose2D{}, Twist2D{}, path, path.back(), world);
  EXPECT_TRUE(planner->last_passing().decisions.empty());  // nothing kept from the last call
}

}  // namespace
}  // namespace bipednav::nav
