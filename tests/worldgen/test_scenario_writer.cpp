// The scenario writer against the strict loader: what is written reads back as the same
// scenario (to the writer's millimetre rounding), and numbers print as documented.
#include <gtest/gtest.h>

#include "sim/scenario/scenario_loader.hpp"
#include "sim/worldgen/scenario_writer.hpp"
#include "sim/worldgen/world_pieces.hpp"

namespace bipednav::sim {
namespace {

TEST(ScenarioWriter, NumbersAreFixedToThreeDecimals) {
  EXPECT_EQ(FormatFixed3(1.25), "1.25");
  EXPECT_EQ(FormatFixed3(3.0), "3");
  EXPECT_EQ(FormatFixed3(-0.0001), "0");
  EXPECT_EQ(FormatFixed3(-0.5), "-0.5");
  EXPECT_EQ(FormatFixed3(2.0004), "2");
  EXPECT_EQ(FormatFixed3(1e6), "1000000");
}

TEST(ScenarioWriter, RoundTripsThroughTheLoader) {
  Scenario s;
  s.name = "written_world";
  s.description = "a \"quoted\" description";
  s.seed = 42;
  s.duration = 61.5;
  s.walls = Walls{{-1.0, -2.0}, {9.0, 2.5}};
  s.obstacles.push_back(Cylinder({1.0, 1.0}, 0.2, 1.5));
  Obstacle box = Box({3.0, -1.0}, {0.5, 1.0}, 1.0, 0.25);
  box.appear = 2.0;
  box.vanish = 30.0;
  s.obstacles.push_back(box);
  s.obstacles.push_back(Pedestrian({{8.0, 0.0}, {4.0, 0.5}, {-0.5, 0.5}}, 0.8, 3.0, true));
  s.obstacles.push_back(PacingPedestrian({6.0, -1.5}, {6.0, 1.5}, 0.5, 1.0));
  s.robot.start = Pose2D{0.0, 0.0, 0.1};
  s.goals = {Goal{0.0, Pose2D{8.0, 1.0, 0.0}}, Goal{20.0, Pose2D{0.5, -1.0, 3.14}}};
  s.success = SuccessCriteria{0.25, 0.3};
  const std::string text = WriteScenarioYaml(s, "first line\nsecond line");
  EXPECT_EQ(text.rfind("# first line\n# second line\nname: written_world\n", 0), 0u) << text;
  auto back = ParseScenario(text, "written.yaml");
  ASSERT_TRUE(back) << back.error() << "\n" << text;
  EXPECT_EQ(back->name, s.name);
  EXPECT_EQ(back->description, s.description);
  EXPECT_EQ(back->seed, 42u);
  EXPECT_DOUBLE_EQ(back->duration, 61.5);
  ASSERT_TRUE(back->walls);
  EXPECT_EQ(back->walls->max, Eigen::Vector2d(9.0, 2.5));
  ASSERT_EQ(back->obstacles.size(), 4u);
  EXPECT_EQ(back->obstacles[1].shape, ObstacleShape::kBox);
  EXPECT_DOUBLE_EQ(back->obstacles[1].yaw, 0.25);
  EXPECT_DOUBLE_EQ(back->obstacles[1].appear, 2.0);
  EXPECT_DOUBLE_EQ(back->obstacles[1].vanish, 30.0);
  const Obstacle& walker = back->obstacles[2];
  ASSERT_TRUE(walker.motion);
  EXPECT_EQ(walker.motion->waypoints.size(), 3u);
  EXPECT_EQ(walker.xy, Eigen::Vector2d(8.0, 0.0));
  EXPECT_EQ(walker.motion->mode, MotionMode::kOnce);
  EXPECT_GE(walker.vanish, 3.0 + (std::hypot(4.0, 0.5) + 4.5) / 0.8);  // leaves once it arrives
  EXPECT_LT(walker.vanish, 3.0 + (std::hypot(4.0, 0.5) + 4.5) / 0.8 + 0.01);
  EXPECT_EQ(back->obstacles[3].motion->mode, MotionMode::kPingpong);
  EXPECT_TRUE(std::isinf(back->obstacles[3].vanish));
  ASSERT_EQ(back->goals.size(), 2u);
  EXPECT_DOUBLE_EQ(back->goals[1].pose.yaw, 3.14);
  EXPECT_DOUBLE_EQ(back->success.xy_tolerance, 0.25);
  // Writing what was read gives the same text (the rounding is idempotent).
  EXPECT_EQ(WriteScenarioYaml(*back, "first line\nsecond line"), text);
}

}  // namespace
}  // namespace bipednav::sim
