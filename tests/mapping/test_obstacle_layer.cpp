// Obstacle layer: marking, clearing along rays, marking wins over clearing, range limits, no
// ghosts behind a moving obstacle, and random observations against the brute-force reference.
#include <gtest/gtest.h>

#include <random>

#include "nav/mapping/layered_costmap.hpp"
#include "nav/mapping/obstacle_layer.hpp"
#include "tests/mapping/reference.hpp"

namespace bipednav::mapping {
namespace {

GridGeometry LayerGeometry() {
  GridGeometry g;
  g.resolution = 0.1;
  g.origin_x = -2.0;
  g.origin_y = -2.0;
  g.width = 40;
  g.height = 40;
  return g;
}

struct Fixture {
  LayeredCostmap map{LayerGeometry(), cost::kFree};
  ObstacleLayer* layer = nullptr;
  explicit Fixture(ObstacleLayerConfig c = {}) {
    layer = static_cast<ObstacleLayer*>(map.AddLayer(ObstacleLayer::Create(c).value()));
  }
  std::uint8_t StateAt(double x, double y) const {
    return layer->states()[layer->geometry().Index(*layer->geometry().WorldToCell(x, y))];
  }
  std::uint8_t CostAt(double x, double y) const { return map.grid().At(*map.grid().geometry.WorldToCell(x, y)); }
};

Observation Obs(Eigen::Vector3f origin, std::vector<Eigen::Vector3f> obstacles, std::vector<Eigen::Vector3f> free) {
  Observation o;
  o.origin = origin;
  o.obstacles = std::move(obstacles);
  o.free_points = std::move(free);
  return o;
}

TEST(ObstacleLayer, MarksAndClearsAlongTheRay) {
  Fixture f;
  f.layer->AddObservation(Obs({0.05f, 0.05f, 0.9f}, {{1.05f, 0.05f, 0.5f}}, {{1.55f, 0.55f, 0.0f}}));
  const MapChange ch = f.map.Update(Pose2D{});
  EXPECT_EQ(f.CostAt(1.05, 0.05), cost::kLethal);
  EXPECT_EQ(f.StateAt(1.05, 0.05), cost::kLethal);
  for (double x = 0.05; x < 1.0; x += 0.1) EXPECT_EQ(f.StateAt(x, 0.05), cost::kFree) << x;
  EXPECT_EQ(f.StateAt(1.55, 0.55), cost::kFree);      // ground end cell is cleared
  EXPECT_EQ(f.StateAt(-1.0, -1.0), cost::kNoInformation);  // never observed
  EXPECT_EQ(f.CostAt(-1.0, -1.0), cost::kFree);        // …and counts as free
  ASSERT_EQ(ch.changed_cells.size(), 1u);             // only the obstacle changed the cost
  EXPECT_EQ(ch.changed_cells[0], *f.map.grid().geometry.WorldToCell(1.05, 0.05));
}

TEST(ObstacleLayer, MarkingWinsOverClearingInTheSameUpdate) {
  Fixture f;
  // The obstacle at (0.55, 0.05) lies on the free ray to (1.55, 0.05) of the same update.
  f.layer->AddObservation(Obs({0.05f, 0.05f, 0.9f}, {}, {{1.55f, 0.05f, 0.0f}}));
  f.layer->AddObservation(Obs({0.05f, 0.05f, 0.9f}, {{0.55f, 0.05f, 0.4f}}, {}));
  f.map.Update(Pose2D{});
  EXPECT_EQ(f.CostAt(0.55, 0.05), cost::kLethal);
  // In a later update the free ray clears it.
  f.layer->AddObservation(Obs({0.05f, 0.05f, 0.9f}, {}, {{1.55f, 0.05f, 0.0f}}));
  const MapChange ch = f.map.Update(Pose2D{});
  EXPECT_EQ(f.CostAt(0.55, 0.05), cost::kFree);
  ASSERT_EQ(ch.changed_cells.size(), 1u);
}

TEST(ObstacleLayer, MovingObstacleLeavesNoGhost) {
  Fixture f;
  const Eigen::Vector3f origin(0.05f, 0.05f, 0.9f);
  auto count_lethal = [&] {
    int n = 0;
    for (auto c : f.map.grid().cells) n += c == cost::kLethal;
    return n;
  };
  // An obstacle walks across y = 1.05 m from x = -0.95 to 1.05 while the floor behind it (y =
  // 1.25 m) is seen, except where the obstacle occludes it.
  for (int step = 0; step <= 20; ++step) {
    const float x = -1.0f + 0.1f * step + 0.05f;
    std::vector<Eigen::Vector3f> floor;
    for (float fx = -1.45f; fx <= 1.5f; fx += 0.05f) {
      const float x_at_obstacle_row = 0.05f + (fx - 0.05f) * (1.0f / 1.2f);
      if (std::fabs(x_at_obstacle_row - x) > 0.1f) floor.emplace_back(fx, 1.25f, 0.0f);
    }
    f.layer->AddObservation(Obs(origin, {{x, 1.05f, 0.5f}}, floor));
    f.map.Update(Pose2D{});
    EXPECT_EQ(f.CostAt(x, 1.05), cost::kLethal);
    // At most the current cell and the one just vacated (still partly occluded) are lethal.
    EXPECT_LE(count_lethal(), 2) << "step " << step;
  }
  // The obstacle leaves; the whole floor is seen free: no lethal cell is left anywhere.
  std::vector<Eigen::Vector3f> floor;
  for (float fx = -1.45f; fx <= 1.5f; fx += 0.05f) floor.emplace_back(fx, 1.25f, 0.0f);
  f.layer->AddObservation(Obs(origin, {}, floor));
  f.map.Update(Pose2D{});
  EXPECT_EQ(count_lethal(), 0);
}

TEST(ObstacleLayer, RangeLimits) {
  ObstacleLayerConfig c;
  c.obstacle_max_range = 1.0;
  c.raytrace_max_range = 1.2;
  Fixture f(c);
  // Seed lethal cells on the line, then look at an obstacle 1.55 m away.
  f.layer->AddObservation(Obs({1.45f, 0.05f, 0.5f}, {{0.55f, 0.05f, 0.3f}, {1.35f, 0.05f, 0.3f}}, {}));
  f.map.Update(Pose2D{});
  ASSERT_EQ(f.CostAt(0.55, 0.05), cost::kLethal);
  ASSERT_EQ(f.CostAt(1.35, 0.05), cost::kLethal);
  f.layer->AddObservation(Obs({-0.45f, 0.05f, 0.9f}, {{1.1f, 0.05f, 0.3f}}, {}));
  f.map.Update(Pose2D{});
  EXPECT_EQ(f.CostAt(0.55, 0.05), cost::kFree);    // within raytrace range: cleared
  EXPECT_EQ(f.CostAt(1.35, 0.05), cost::kLethal);  // beyond raytrace range: kept
  EXPECT_EQ(f.CostAt(1.15, 0.05), cost::kFree);    // beyond obstacle range: not marked
}

TEST(ObstacleLayer, RandomObservationsMatchReference) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> u(-2.6f, 2.6f);  // some points fall outside the grid
  std::uniform_real_distribution<float> o(-1.0f, 1.0f);
  ObstacleLayerConfig c;
  c.obstacle_max_range = 2.0;
  c.raytrace_max_range = 2.5;
  Fixture f(c);
  std::vector<std::uint8_t> state(LayerGeometry().size(), cost::kNoInformation);
  for (int update = 0; update < 30; ++update) {
    std::vector<Observation> batch;
    const int n_obs = 1 + update % 3;
    for (int k = 0; k < n_obs; ++k) {
      Observation obs;
      obs.origin = Eigen::Vector3f(o(rng), o(rng), 0.9f);
      for (int p = 0; p < 40; ++p) obs.free_points.emplace_back(u(rng), u(rng), 0.0f);
      for (int p = 0; p < 15; ++p) obs.obstacles.emplace_back(u(rng), u(rng), 0.5f);
      batch.push_back(obs);
      f.layer->AddObservation(obs);
    }
    const CostGrid before = f.map.grid();
    const MapChange ch = f.map.Update(Pose2D{});
    reference::ApplyObservations(LayerGeometry(), c, batch, &state);
    ASSERT_EQ(f.layer->states(), state) << "update " << update;
    const CostGrid want = reference::Compose(LayerGeometry(), state, cost::kFree, nullptr);
    ASSERT_EQ(f.map.grid().cells, want.cells);
    EXPECT_FALSE(ch.geometry_changed);
    EXPECT_TRUE(reference::SameCells(ch.changed_cells, reference::WorldDiff(before, f.map.grid(), cost::kFree)));
  }
}

TEST(ObstacleLayer, NoObservationsNoChange) {
  Fixture f;
  const MapChange ch = f.map.Update(Pose2D{});
  EXPECT_TRUE(ch.changed_cells.empty());
  EXPECT_TRUE(f.map.last_window().empty());
}

}  // namespace
}  // namespace bipednav::mapping
