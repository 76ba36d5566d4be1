// Inflation layer: costs against costmap_2d's formula at several distances, a single obstacle
// against the formula everywhere, and random incremental updates against exhaustive inflation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav/mapping/inflation_layer.hpp"
#include "nav/mapping/layered_costmap.hpp"
#include "nav/mapping/obstacle_layer.hpp"
#include "tests/mapping/reference.hpp"

namespace bipednav::mapping {
namespace {

TEST(InflationCost, FormulaAtSeveralDistances) {
  const InflationLayerConfig c;  // robot_radius 0.30, inflation_radius 0.55, cost_scaling_factor 10
  EXPECT_EQ(InflationCost(0.0, c), cost::kLethal);
  EXPECT_EQ(InflationCost(0.05, c), cost::kInscribed);
  EXPECT_EQ(InflationCost(0.30, c), cost::kInscribed);
  // 252 exp(-10 (d - 0.3)), by hand: 152.85, 92.71, 35.86, 34.10, 20.69.
  EXPECT_EQ(InflationCost(0.35, c), 152);
  EXPECT_EQ(InflationCost(0.40, c), 92);
  EXPECT_EQ(InflationCost(std::hypot(7, 7) * 0.05, c), 35);
  EXPECT_EQ(InflationCost(0.50, c), 34);
  EXPECT_EQ(InflationCost(11 * 0.05, c), 20);  // exactly at inflation_radius
  EXPECT_EQ(InflationCost(0.56, c), cost::kFree);
}

TEST(InflationCost, RejectsBadConfig) {
  InflationLayerConfig c;
  c.inflation_radius = 0.2;  // < robot_radius
  EXPECT_FALSE(InflationLayer::Create(c).ok());
  c = InflationLayerConfig{};
  c.cost_scaling_factor = 0.0;
  EXPECT_FALSE(InflationLayer::Create(c).ok());
}

GridGeometry Geometry(double res = 0.05, int w = 60, int h = 50) {
  GridGeometry g;
  g.resolution = res;
  g.origin_x = -1.0;
  g.origin_y = -1.0;
  g.width = w;
  g.height = h;
  return g;
}

struct Stack {
  LayeredCostmap map;
  ObstacleLayer* obstacle;
  explicit Stack(const GridGeometry& g, const InflationLayerConfig& ic = {}) : map(g, cost::kFree) {
    obstacle = static_cast<ObstacleLayer*>(map.AddLayer(ObstacleLayer::Create({}).value()));
    map.AddLayer(InflationLayer::Create(ic).value());
  }
};

TEST(InflationLayer, SingleObstacleFollowsTheFormulaEverywhere) {
  const GridGeometry g = Geometry();
  Stack s(g);
  Observation o;
  o.origin = Eigen::Vector3f(0.0f, 0.0f, 0.9f);
  const Cell centre{30, 25};
  o.obstacles.emplace_back(static_cast<float>(g.CellCenterX(centre.i)), static_cast<float>(g.CellCenterY(centre.j)), 0.5f);
  s.obstacle->AddObservation(o);
  s.map.Update(Pose2D{});
  const InflationLayerConfig c;
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) {
      const double d = std::hypot(i - centre.i, j - centre.j) * g.resolution;  // centre distance
      ASSERT_EQ(s.map.grid().At(Cell{i, j}), InflationCost(d, c)) << i << "," << j;
    }
  }
  EXPECT_EQ(s.map.grid().At(Cell{30 + 7, 25}), 152);  // d = 0.35 m
  EXPECT_EQ(s.map.grid().At(Cell{30, 25 - 10}), 34);  // d = 0.50 m
}

TEST(InflationLayer, RandomIncrementalUpdatesMatchExhaustiveInflation) {
  const GridGeometry g = Geometry(0.05, 70, 55);
  InflationLayerConfig ic;
  ic.robot_radius = 0.2;
  ic.inflation_radius = 0.45;
  ic.cost_scaling_factor = 5.0;
  Stack s(g, ic);
  std::vector<std::uint8_t> state(g.size(), cost::kNoInformation);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> ux(-1.0f, 2.5f), uy(-1.0f, 1.75f), small(-0.3f, 0.3f);
  for (int update = 0; update < 25; ++update) {
    Observation o;
    o.origin = Eigen::Vector3f(small(rng) + 0.7f, small(rng) + 0.3f, 0.9f);
    // Blobs of obstacle points (so interior lethal cells exist) and scattered floor points.
    for (int b = 0; b < 3; ++b) {
      const float bx = ux(rng), by = uy(rng);
      for (int p = 0; p < 30; ++p) o.obstacles.emplace_back(bx + 0.3f * small(rng), by + 0.3f * small(rng), 0.5f);
    }
    for (int p = 0; p < 60; ++p) o.free_points.emplace_back(ux(rng), uy(rng), 0.0f);
    const CostGrid before = s.map.grid();
    s.obstacle->AddObservation(o);
    const MapChange ch = s.map.Update(Pose2D{});
    reference::ApplyObservations(g, ObstacleLayerConfig{}, {o}, &state);
    const CostGrid want = reference::Compose(g, state, cost::kFree, &ic);
    ASSERT_EQ(s.map.grid().cells, want.cells) << "update " << update;
    ASSERT_TRUE(reference::SameCells(ch.changed_cells, reference::WorldDiff(before, s.map.grid(), cost::kFree)));
  }
}

TEST(InflationLayer, UnknownCellsOnlyTakeInscribedOrLethal) {
  const GridGeometry g = Geometry(0.1, 30, 30);
  LayeredCostmap map(g, cost::kNoInformation);
  ObstacleLayerConfig oc;
  oc.unknown_cost = cost::kNoInformation;
  auto* obstacle = static_cast<ObstacleLayer*>(map.AddLayer(ObstacleLayer::Create(oc).value()));
  const InflationLayerConfig ic;
  map.AddLayer(InflationLayer::Create(ic).value());
  Observation o;
  o.origin = Eigen::Vector3f(0.55f, 0.55f, 0.9f);
  o.obstacles.emplace_back(0.55f, 0.55f, 0.5f);  // no ray: everything else stays unknown
  obstacle->AddObservation(o);
  map.Update(Pose2D{});
  std::vector<std::uint8_t> state(g.size(), cost::kNoInformation);
  reference::ApplyObservations(g, oc, {o}, &state);
  EXPECT_EQ(map.grid().cells, reference::Compose(g, state, cost::kNoInformation, &ic).cells);
  const Cell c = *g.WorldToCell(0.55, 0.55);
  EXPECT_EQ(map.grid().At(Cell{c.i + 2, c.j}), cost::kInscribed);        // 0.2 m
  EXPECT_EQ(map.grid().At(Cell{c.i + 4, c.j}), cost::kNoInformation);    // 0.4 m: stays unknown
}

}  // namespace
}  // namespace bipednav::mapping
