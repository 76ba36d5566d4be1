// Band layout, initialisation, resizing and warm start; homotopy signatures; feasibility checks;
// obstacle extraction from a CostGrid — each against hand-computed geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/costgrid_obstacles.hpp"
#include "nav/planning/teb/feasibility.hpp"
#include "nav/planning/teb/homotopy.hpp"
#include "nav/planning/teb/teb_planner.hpp"

namespace bipednav::planning {
namespace {

TEST(Band, InterleavedLayout) {
  const Band b = Band::FromPoses({{1, 2, 0.1}, {3, 4, 0.2}, {5, 6, 0.3}}, {0.5, 0.7});
  ASSERT_EQ(b.b.size(), 11);  // 4n − 1
  EXPECT_EQ(b.b[3], 0.5);
  EXPECT_EQ(b.b[4], 3.0);
  EXPECT_EQ(b.b[7], 0.7);
  EXPECT_EQ(b.b[10], 0.3);
  EXPECT_DOUBLE_EQ(b.TotalTime(), 1.2);
  EXPECT_DOUBLE_EQ(b.TimeAt(1), 0.5);
  EXPECT_EQ(b.TimedPoses()[2].pose.x, 5.0);
}

TEST(Band, InitAlongPathSpacingOrientationAndEnds) {
  TebConfig c;
  const Band b = InitBandAlongPath({{0, 0}, {1.2, 0}, {1.2, 0.9}}, 0.3, 1.0, c);
  const double step = c.max_vel_x * c.dt_ref;
  EXPECT_EQ(b.X(0), 0.0);
  EXPECT_EQ(b.Theta(0), 0.3);  // start yaw kept
  EXPECT_NEAR(b.X(b.NumPoses() - 1), 1.2, 1e-12);
  EXPECT_NEAR(b.Y(b.NumPoses() - 1), 0.9, 1e-12);
  EXPECT_NEAR(AngleDiff(b.Theta(b.NumPoses() - 1), 1.0), 0.0, 1e-12);  // goal yaw at the end
  for (int k = 0; k < b.NumSegments(); ++k) {
    EXPECT_LE((b.Position(k + 1) - b.Position(k)).norm(), step + 1e-9);
    EXPECT_GE(b.Dt(k), (b.Position(k + 1) - b.Position(k)).norm() / c.max_vel_x - 1e-12);
  }
  // Interior poses face along their segment.
  EXPECT_NEAR(b.Theta(2), 0.0, 1e-12);
  EXPECT_NEAR(b.Theta(b.NumPoses() - 2), M_PI / 2, 1e-12);
  // A degenerate path still gives min_samples poses.
  const Band r = InitBandAlongPath({{1, 1}, {1, 1}}, 0.0, 1.0, c);
  EXPECT_GE(r.NumPoses(), c.min_samples);
}

TEST(Band, AutoResizeKeepsDtNearReference) {
  TebConfig c;
  std::vector<Pose2D> poses;
  std::vector<double> dts;
  for (int k = 0; k < 6; ++k) poses.push_back({0.2 * k, 0.0, 0.0});
  dts = {0.9, 0.05, 0.05, 0.3, 0.3};
  Band b = Band::FromPoses(poses, dts);
  const double total = b.TotalTime();
  for (int i = 0; i < 5 && AutoResize(b, c); ++i) {
  }
  EXPECT_NEAR(b.TotalTime(), total, 1e-12);  // time is redistributed, never lost
  EXPECT_EQ(b.X(0), 0.0);
  EXPECT_EQ(b.X(b.NumPoses() - 1), 1.0);     // ends untouched
  for (int k = 0; k < b.NumSegments(); ++k) {
    EXPECT_LE(b.Dt(k), c.dt_ref + c.dt_hysteresis) << k;
  }
}

TEST(Band, WarmStartDropsPassedPosesAndReinitsOnGoalJump) {
  TebConfig c;
  Band b = InitBandAlongPath({{0, 0}, {2, 0}}, 0.0, 0.0, c);
  const int n = b.NumPoses();
  ASSERT_TRUE(UpdateBandEnds(b, {0.31, 0.01, 0.0}, {2.1, 0.0, 0.0}, c));
  EXPECT_LT(b.NumPoses(), n);
  EXPECT_EQ(b.X(0), 0.31);
  EXPECT_EQ(b.X(b.NumPoses() - 1), 2.1);
  Band copy = b;
  EXPECT_FALSE(UpdateBandEnds(b, {0.3, 0.0, 0.0}, {2.1, 1.5, 0.0}, c));
  EXPECT_EQ(copy.b, b.b);  // untouched
}

TEST(LocalPlan, TruncatesAtLookaheadAndFlagsTheFinalGoal) {
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i <= 50; ++i) path.push_back({0.1 * i, 0.0});
  bool final_goal = true;
  const auto lp = LookaheadPath(path, {0.52, 0.1, 0.0}, {5.0, 0.0, 0.0}, 2.0, &final_goal);
  EXPECT_FALSE(final_goal);
  EXPECT_EQ(lp.front(), Eigen::Vector2d(0.52, 0.1));
  double len = 0.0;
  for (std::size_t i = 1; i < lp.size(); ++i) len += (lp[i] - lp[i - 1]).norm();
  EXPECT_NEAR(len, 2.0, 1e-9);
  const auto lp2 = LookaheadPath(path, {4.0, 0.0, 0.0}, {5.0, 0.0, 0.0}, 2.0, &final_goal);
  EXPECT_TRUE(final_goal);
  EXPECT_EQ(lp2.back(), Eigen::Vector2d(5.0, 0.0));
}

TEST(Homotopy, WindingSignatureSeparatesLeftAndRight) {
  const ObstacleList obs = {{{1.0, 0.0}, 0.1, {0, 0}}, {{1.1, 0.05}, 0.1, {0, 0}}, {{3.0, 3.0}, 0.1, {0, 0}}};
  const auto clusters = ClusterObstacles(obs, 0.7);
  ASSERT_EQ(clusters.size(), 2u);  // the first two are one cluster (gap < 0.7 m)
  EXPECT_EQ(clusters[0].members.size(), 2u);
  const std::vector<Eigen::Vector2d> left = {{0, 0}, {1.0, 1.0}, {2, 0}};
  const std::vector<Eigen::Vector2d> right = {{0, 0}, {1.0, -1.0}, {2, 0}};
  const std::vector<Eigen::Vector2d> right2 = {{0, 0}, {0.5, -0.4}, {1.5, -0.6}, {2, 0}};
  const auto sl = WindingSignature(left, clusters), sr = WindingSignature(right, clusters);
  EXPECT_LT(sl[0], -2.0);  // clockwise around the cluster: passing left
  EXPECT_GT(sr[0], 2.0);
  EXPECT_FALSE(SameHomotopyClass(sl, sr));
  EXPECT_TRUE(SameHomotopyClass(sr, WindingSignature(right2, clusters)));
  // Candidate paths: the reference (straight through) plus one per side, pairwise distinct.
  TebConfig c;
  const auto cands = CandidatePaths({{0, 0}, {2, 0}}, obs, clusters, c);
  ASSERT_EQ(cands.size(), 2u);  // straight line is on one side already; the other side added
  EXPECT_FALSE(SameHomotopyClass(WindingSignature(cands[0], clusters), WindingSignature(cands[1], clusters)));
}

TEST(Feasibility, ClearanceMatchesAnalyticGeometry) {
  const ObstacleList obs = {{{1.0, 0.5}, 0.1, {0, 0}}};
  const Band b = Band::FromPoses({{0, 0, 0}, {2, 0, 0}}, {4.0});
  EXPECT_NEAR(BandClearance(b, obs, 0.01), 0.4, 1e-9);  // closest point (1, 0) is on a sample
  EXPECT_TRUE(BandCollisionFree(b, obs, 0.3));
  EXPECT_FALSE(BandCollisionFree(b, obs, 0.45));
  // A moving obstacle arriving at (1, 0) exactly when the band passes there (t = 2 s).
  const ObstacleList mov = {{{1.0, 1.0}, 0.1, {0.0, -0.5}}};
  EXPECT_NEAR(BandClearance(b, mov, 0.01), -0.1, 1e-9);
  EXPECT_FALSE(BandCollisionFree(b, mov, 0.3));
  // Checked only over the first 1.5 s of band time, the meeting at t = 2 s is not seen: the
  // closest approach before then is at t = 1.5 (band at (0.75, 0), obstacle at (1, 0.25)).
  EXPECT_NEAR(BandClearance(b, mov, 0.01, 1.5), std::hypot(0.25, 0.25) - 0.1, 1e-9);
  EXPECT_TRUE(BandCollisionFree(b, mov, 0.2, 1.5));
  EXPECT_FALSE(BandCollisionFree(b, mov, 0.3, 2.0));
  // A static obstacle is checked over the whole band whatever the horizon.
  EXPECT_FALSE(BandCollisionFree(b, obs, 0.45, 0.0));
}

TEST(Feasibility, CostmapFootprint) {
  GridGeometry g{0.05, 0.0, 0.0, 40, 40};
  CostGrid grid(g, cost::kFree);
  EXPECT_TRUE(FootprintFree(grid, 1.0, 1.0, 0.3));
  grid.At(Cell{26, 20}) = cost::kLethal;  // centre (1.325, 1.025): 0.326 m from (1, 1)
  EXPECT_TRUE(FootprintFree(grid, 1.0, 1.0, 0.3));
  EXPECT_FALSE(FootprintFree(grid, 1.0, 1.0, 0.33));
  grid.At(Cell{20, 20}) = cost::kInscribed;  // centre cell inscribed: collision
  EXPECT_FALSE(FootprintFree(grid, 1.01, 1.01, 0.0));
  // One footprint rule (nav/common/swept_circle.hpp): partly outside the map, or over a
  // never-observed cell, is not free; an inscribed cell under the circle (not the centre) is.
  EXPECT_FALSE(FootprintFree(grid, 1.9, 1.9, 0.3));
  EXPECT_TRUE(FootprintFree(grid, 1.6, 1.6, 0.3));  // 0.3 m from the edge at 2.0: cells all inside
  grid.At(Cell{30, 30}) = cost::kNoInformation;      // centre (1.525, 1.525)
  EXPECT_FALSE(FootprintFree(grid, 1.6, 1.6, 0.3));
  grid.At(Cell{30, 30}) = cost::kInscribed;
  EXPECT_TRUE(FootprintFree(grid, 1.6, 1.6, 0.3));
  // Band check: a band into the lethal cell fails at its first pose that touches it …
  const Band into = Band::FromPoses({{0.5, 1.025, 0}, {0.8, 1.025, 0}, {1.1, 1.025, 0}}, {0.5, 0.5});
  EXPECT_EQ(FirstCostmapCollision(grid, into, 5, 0.3), 2);
  // … but a robot already too close may move (the obstacle-list check governs backing off).
  const Band away = Band::FromPoses({{1.2, 1.025, M_PI}, {1.0, 1.025, M_PI}}, {0.5});
  EXPECT_EQ(FirstCostmapCollision(grid, away, 5, 0.3), -1);
}

TEST(CostGridObstacles, LethalCellsWithinRadiusDecimated) {
  GridGeometry g{0.05, -2.0, -2.0, 80, 80};
  CostGrid grid(g, cost::kFree);
  // A 0.5 × 1.0 m box of lethal cells centred at (1, 0), an inscribed ring cell and unknown cells.
  for (int j = 0; j < 80; ++j) {
    for (int i = 0; i < 80; ++i) {
      const double x = g.CellCenterX(i), y = g.CellCenterY(j);
      if (std::abs(x - 1.0) < 0.25 && std::abs(y) < 0.5) grid.At(Cell{i, j}) = cost::kLethal;
    }
  }
  grid.At(*g.WorldToCell(-1.0, -1.0)) = cost::kInscribed;
  grid.At(*g.WorldToCell(-1.0, 1.0)) = cost::kNoInformation;
  grid.At(*g.WorldToCell(-1.9, -1.9)) = cost::kLethal;  // beyond max_radius
  CostGridObstacleConfig cfg;
  auto ex = CostGridObstacleExtractor::Create(cfg);
  ASSERT_TRUE(ex.ok());
  const ObstacleList obs = ex->Extract(grid, {0.0, 0.0, 0.0});
  // Brute force: the set of 2 × 2-cell buckets holding a lethal cell within 2 m of the robot,
  // and every such cell's square lies inside some obstacle circle.
  std::set<std::pair<int, int>> keys;
  int covered = 0, lethal = 0;
  for (int j = 0; j < 80; ++j) {
    for (int i = 0; i < 80; ++i) {
      const double x = g.CellCenterX(i), y = g.CellCenterY(j);
      if (grid.At(Cell{i, j}) != cost::kLethal || std::hypot(x, y) > 2.0) continue;
      keys.insert({i / 2, j / 2});
      ++lethal;
      bool in = false;
      for (const TebObstacle& o : obs) {
        bool all = true;
        for (double dx : {-0.025, 0.025}) {
          for (double dy : {-0.025, 0.025}) {
            all = all && (Eigen::Vector2d(x + dx, y + dy) - o.position).norm() <= o.radius + 1e-9;
          }
        }
        in = in || all;
      }
      covered += in;
    }
  }
  EXPECT_EQ(obs.size(), keys.size());
  EXPECT_EQ(covered, lethal);
  for (const TebObstacle& o : obs) {
    EXPECT_LE(std::abs(o.position.x() - 1.0), 0.25);
    EXPECT_LE(std::abs(o.position.y()), 0.5);
    EXPECT_LE(o.radius, std::hypot(0.05, 0.05) + 1e-9);  // at most a 2 × 2-cell bucket
  }
  // Nearest first, and the bound on the number of points keeps the nearest ones.
  for (std::size_t i = 1; i < obs.size(); ++i) {
    EXPECT_LE(obs[i - 1].position.norm(), obs[i].position.norm() + 1e-12);
  }
  cfg.max_points = 7;
  const ObstacleList few = CostGridObstacleExtractor::Create(cfg)->Extract(grid, {0.0, 0.0, 0.0});
  ASSERT_EQ(few.size(), 7u);
  for (std::size_t i = 0; i < few.size(); ++i) EXPECT_EQ(few[i].position, obs[i].position);
  cfg.max_points = 0;
  EXPECT_FALSE(CostGridObstacleExtractor::Create(cfg).ok());
}

}  // namespace
}  // namespace bipednav::planning
