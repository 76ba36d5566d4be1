// The procedural families against independent checks: every world reads back through the strict
// loader, the robot can reach every goal by a flood fill over the ground-truth occupancy (not the
// generator's A*), people walk inside the hall and never through walls (their schedule sampled
// with obstacle_motion's StateAt), the same request gives the same bytes, and the difficulty
// moves what it documents.
#include <gtest/gtest.h>

#include <cstdio>

#include "sim/reachability/clearance_field.hpp"
#include "sim/scenario/footprint.hpp"
#include "sim/scenario/obstacle_motion.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/worldgen/generator.hpp"
#include "sim/worldgen/world_pieces.hpp"
#include "tests/reachability/flood_fill_reference.hpp"

namespace bipednav::sim {
namespace {

Scenario Generate(WorldFamily family, int pct, std::uint64_t seed, int index) {
  auto world = GenerateWorld(GenerateRequest{family, pct, seed, index});
  EXPECT_TRUE(world) << (world ? "" : world.error());
  if (!world) return {};
  auto s = ParseScenario(world->yaml, world->name + ".yaml");
  EXPECT_TRUE(s) << (s ? "" : s.error()) << "\n" << world->yaml;
  return s ? *s : Scenario{};
}

bool Reachable(const Scenario& s) {
  const ClearanceField field = ClearanceField::ForScenario(s);
  Eigen::Vector2d from(s.robot.start.x, s.robot.start.y);
  std::vector<Eigen::Vector2d> points{from};
  for (const Goal& g : s.goals) points.emplace_back(g.pose.x, g.pose.y);
  const PlanarBounds bounds = field.SearchBounds(points, 2.5);
  for (const Goal& g : s.goals) {
    const Eigen::Vector2d to(g.pose.x, g.pose.y);
    if (!FloodFillReaches(field, bounds, from, to, kRobotFootprintRadius + 0.01)) return false;
    from = to;
  }
  return true;
}

class EveryFamily : public ::testing::TestWithParam<WorldFamily> {};

TEST_P(EveryFamily, WorldsAreValidAndReachableAtEveryDifficulty) {
  for (int pct : {0, 25, 50, 80, 100}) {
    for (int index = 0; index < 6; ++index) {
      const Scenario s = Generate(GetParam(), pct, 7, index);
      SCOPED_TRACE(s.name);
      char expected[64];
      std::snprintf(expected, sizeof expected, "%s_d%03d_s7_%03d", ToString(GetParam()), pct, index);
      EXPECT_EQ(s.name, expected);
      EXPECT_TRUE(Reachable(s));
      EXPECT_LE(s.duration, 100.0);  // short runs: sweeps and CI stay in budget
    }
  }
}

TEST_P(EveryFamily, SameRequestSameBytesOtherSeedOtherWorld) {
  const GenerateRequest r{GetParam(), 60, 3, 4};
  auto a = GenerateWorld(r), b = GenerateWorld(r);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->yaml, b->yaml);
  auto other = GenerateWorld(GenerateRequest{GetParam(), 60, 4, 4});
  ASSERT_TRUE(other);
  EXPECT_NE(a->yaml, other->yaml);
}

INSTANTIATE_TEST_SUITE_P(Families, EveryFamily, ::testing::ValuesIn(AllWorldFamilies()),
                         [](const ::testing::TestParamInfo<WorldFamily>& p) { return std::string(ToString(p.param)); });

TEST(Pedestrians, ArchetypesCycleAndPeopleStayInsideAndOffWalls) {
  const char* const archetypes[] = {"crossing", "head_on", "overtaking", "group", "doorway", "stop_in_path"};
  for (int pct : {0, 50, 100}) {
    for (int index = 0; index < 6; ++index) {
      const Scenario s = Generate(WorldFamily::kPedestrians, pct, 1, index);
      SCOPED_TRACE(s.name);
      EXPECT_NE(s.description.find(archetypes[index]), std::string::npos) << s.description;
      ASSERT_TRUE(s.walls);
      int people = 0;
      for (const Obstacle& o : s.obstacles) {
        if (!o.is_dynamic()) continue;
        ++people;
        for (double t = 0.0; t < s.duration; t += 0.1) {
          const ObstacleState st = StateAt(o, t);
          if (!st.present) continue;
          const Eigen::Vector2d p(st.x, st.y);
          EXPECT_GE(DistanceInsideWalls(*s.walls, p), o.radius) << "t = " << t;
          for (const Obstacle& wall : s.obstacles) {
            if (!wall.is_dynamic()) {
              EXPECT_GT(DistanceToObstacle(wall, wall.xy, p), o.radius) << "t = " << t;
            }
          }
        }
      }
      EXPECT_GE(people, 1 + (pct == 100 ? 2 : 0));  // the encounter, plus round(2 d) pacing
    }
  }
}

TEST(Pedestrians, TheOneWhoStopsInThePathBlocksTheStraightRoute) {
  const Scenario s = Generate(WorldFamily::kPedestrians, 50, 2, 5);
  const std::vector<PlacedObstacle> blocking = BlockingObstacles(s);
  ASSERT_EQ(blocking.size(), 1u);  // the person standing in the path, nothing else
  EXPECT_LT(std::abs(blocking[0].center.y()), 0.31);
}

TEST(Difficulty, MovesWhatItDocuments) {
  auto count = [](WorldFamily f, int pct) { return Generate(f, pct, 5, 0).obstacles.size(); };
  EXPECT_LT(count(WorldFamily::kForest, 0), count(WorldFamily::kForest, 100));  // denser forest
  EXPECT_GT(count(WorldFamily::kOpen, 0), count(WorldFamily::kOpen, 100));      // fewer landmarks
  EXPECT_LT(count(WorldFamily::kRooms, 0), count(WorldFamily::kRooms, 100));    // more rooms, walls
  const Scenario easy = Generate(WorldFamily::kPedestrians, 0, 5, 1), hard = Generate(WorldFamily::kPedestrians, 100, 5, 1);
  EXPECT_GT(easy.walls->max.y() - easy.walls->min.y(), hard.walls->max.y() - hard.walls->min.y());  // narrower
  EXPECT_GT(hard.obstacles.front().motion->speed, easy.obstacles.front().motion->speed);              // faster
}

TEST(Difficulty, StepsOfAHundredth) {
  EXPECT_EQ(*DifficultyPercent(0.35), 35);
  EXPECT_EQ(*DifficultyPercent(1.0), 100);
  EXPECT_FALSE(DifficultyPercent(0.355));
  EXPECT_FALSE(DifficultyPercent(1.5));
  EXPECT_FALSE(DifficultyPercent(-0.1));
}

}  // namespace
}  // namespace bipednav::sim
