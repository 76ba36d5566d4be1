// Valid scenarios load with the values and defaults of docs/scenario-format.md; the paper
// scenarios hold the setups of the paper's four experiments.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/scenario/obstacle_motion.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tests/docs/markdown_blocks.hpp"

namespace bipednav::sim {
namespace {

std::string ScenarioDir() { return std::string(BIPEDNAV_SOURCE_DIR) + "/scenarios"; }

Scenario LoadOrDie(const std::string& file) {
  Result<Scenario> r = LoadScenario(ScenarioDir() + "/" + file);
  EXPECT_TRUE(r.ok()) << r.error();
  return r.ok() ? *r : Scenario{};
}

// The example of docs/scenario-format.md, read from the page itself (its first ```yaml block),
// so the documented example is the one that must load, with the values it shows.
std::string DocumentedExample() {
  const std::vector<std::string> blocks =
      docs::FencedBlocks(docs::ReadTextFile(std::string(BIPEDNAV_SOURCE_DIR) + "/docs/scenario-format.md"),
                         "yaml");
  EXPECT_FALSE(blocks.empty()) << "docs/scenario-format.md has no ```yaml block";
  return blocks.empty() ? std::string() : blocks.front();
}

TEST(ScenarioLoader, DocumentedExampleLoadsWithEveryValue) {
  const Result<Scenario> r = ParseScenario(DocumentedExample(), "example.yaml");
  ASSERT_TRUE(r.ok()) << r.error();
  const Scenario& s = *r;
  EXPECT_EQ(s.name, "doc_example");
  EXPECT_EQ(s.description, "A room with two posts, a box and a walker crossing the route.");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.duration, 80.0);
  ASSERT_TRUE(s.walls.has_value());
  EXPECT_EQ(s.walls->min, Eigen::Vector2d(-0.5, -0.5));
  EXPECT_EQ(s.walls->max, Eigen::Vector2d(6.5, 6.5));
  ASSERT_EQ(s.obstacles.size(), 4u);
  EXPECT_EQ(s.obstacles[0].shape, ObstacleShape::kCylinder);
  EXPECT_EQ(s.obstacles[0].xy, Eigen::Vector2d(1.5, 1.5));
  EXPECT_EQ(s.obstacles[0].radius, 0.15);
  EXPECT_EQ(s.obstacles[0].height, 1.2);
  EXPECT_EQ(s.obstacles[0].appear, 0.0);
  EXPECT_TRUE(std::isinf(s.obstacles[0].vanish));
  EXPECT_EQ(s.obstacles[1].appear, 10.0);
  EXPECT_EQ(s.obstacles[1].vanish, 60.0);
  EXPECT_FALSE(StateAt(s.obstacles[1], 9.9).present);
  EXPECT_TRUE(StateAt(s.obstacles[1], 10.0).present);
  EXPECT_FALSE(StateAt(s.obstacles[1], 60.0).present);
  EXPECT_EQ(s.obstacles[2].shape, ObstacleShape::kBox);
  EXPECT_EQ(s.obstacles[2].size, Eigen::Vector2d(0.5, 1.0));
  EXPECT_EQ(s.obstacles[2].yaw, 0.3);
  const Obstacle& walker = s.obstacles[3];
  ASSERT_TRUE(walker.is_dynamic());
  EXPECT_EQ(walker.xy, Eigen::Vector2d(3.0, 0.0));  // xy omitted: the first waypoint
  EXPECT_EQ(walker.motion->waypoints.size(), 2u);
  EXPECT_EQ(walker.motion->speed, 0.5);
  EXPECT_EQ(walker.motion->start, 4.0);
  EXPECT_EQ(walker.motion->mode, MotionMode::kPingpong);
  // As documented: waits until t = 4 s, then 6 m at 0.5 m/s to the far end, and back.
  EXPECT_NEAR(StateAt(walker, 4.0).y, 0.0, 1e-12);
  EXPECT_NEAR(StateAt(walker, 10.0).y, 3.0, 1e-12);
  EXPECT_NEAR(StateAt(walker, 22.0).y, 3.0, 1e-12);
  EXPECT_NEAR(StateAt(walker, 22.0).vy, -0.5, 1e-12);
  EXPECT_EQ(s.robot.start.x, 0.5);
  EXPECT_EQ(s.robot.start.y, 0.5);
  EXPECT_EQ(s.robot.controller, ControllerKind::kStandin);
  ASSERT_EQ(s.goals.size(), 2u);
  EXPECT_EQ(s.goals[0].time, 0.0);
  EXPECT_EQ(s.goals[1].time, 25.0);
  EXPECT_EQ(s.goals[1].pose.yaw, 3.14);
  EXPECT_EQ(s.success.xy_tolerance, 0.2);
  EXPECT_EQ(s.success.yaw_tolerance, 0.2);
  // nav: and sensors: stay raw here; tests/docs checks that `bipednav config` applies them.
  ASSERT_TRUE(s.nav.IsMap());
  EXPECT_EQ(s.nav.size(), 2u);
  EXPECT_EQ(s.nav["max_vel_x"].as<double>(), 0.4);
  ASSERT_TRUE(s.sensors.IsMap());
  EXPECT_EQ(s.sensors.size(), 2u);
  EXPECT_EQ(s.source, "example.yaml");
}

TEST(ScenarioLoader, DefaultsApplyToAMinimalFile) {
  const Result<Scenario> r = ParseScenario(
      "name: minimal\nduration: 10\nrobot: {start: [0, 0, 0]}\ngoals: [{pose: [2, 0, 0]}]\n"
      "world:\n  obstacles:\n"
      "    - {shape: box, xy: [5, 5], size: [1, 2], height: 1}\n"
      "    - {shape: cylinder, radius: 0.2, height: 1, motion: {waypoints: [[5, 0]], speed: 1}}\n",
      "minimal.yaml");
  ASSERT_TRUE(r.ok()) << r.error();
  const Scenario& s = *r;
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.seed, 0u);
  EXPECT_FALSE(s.walls.has_value());
  EXPECT_EQ(s.robot.controller, ControllerKind::kStandin);
  EXPECT_EQ(s.goals[0].time, 0.0);
  EXPECT_EQ(s.success.xy_tolerance, 0.2);
  EXPECT_EQ(s.success.yaw_tolerance, 0.2);
  EXPECT_TRUE(s.nav.IsMap());
  EXPECT_TRUE(s.sensors.IsMap());
  const Obstacle& box = s.obstacles[0];
  EXPECT_EQ(box.yaw, 0.0);
  EXPECT_EQ(box.appear, 0.0);
  EXPECT_TRUE(std::isinf(box.vanish));
  EXPECT_FALSE(box.is_dynamic());
  const Obstacle& dyn = s.obstacles[1];
  EXPECT_EQ(dyn.motion->start, 0.0);
  EXPECT_EQ(dyn.motion->mode, MotionMode::kOnce);
  EXPECT_EQ(dyn.xy, Eigen::Vector2d(5.0, 0.0));
}

TEST(ScenarioLoader, KeepsNavAndSensorOverridesRaw) {
  const Result<Scenario> r = ParseScenario(
      "name: raw\nduration: 10\nrobot: {start: [0, 0, 0], controller: digit}\n"
      "goals: [{time: 0, pose: [2, 0, 0]}]\nseed: 42\n"
      "nav: {max_vel_x: 0.4, teb: {min_obstacle_dist: 0.3}}\nsensors:\n",
      "raw.yaml");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->seed, 42u);
  EXPECT_EQ(r->robot.controller, ControllerKind::kDigit);
  EXPECT_DOUBLE_EQ(r->nav["max_vel_x"].as<double>(), 0.4);
  EXPECT_DOUBLE_EQ(r->nav["teb"]["min_obstacle_dist"].as<double>(), 0.3);
  EXPECT_TRUE(r->sensors.IsMap());  // `sensors:` with nothing: an empty map
  EXPECT_EQ(r->sensors.size(), 0u);
}

TEST(ScenarioLoader, AcceptsXyEqualToTheFirstWaypointAndTimedObstacles) {
  const Result<Scenario> r = ParseScenario(
      "name: timed\nduration: 30\nrobot: {start: [0, 0, 0]}\n"
      "goals: [{time: 1, pose: [4, 0, 0]}, {time: 20, pose: [0, 4, 1.5]}]\n"
      "world:\n  obstacles:\n"
      // On the first goal, but gone before that goal is given: allowed.
      "    - {shape: cylinder, xy: [4, 0], radius: 0.2, height: 1, vanish: 0.5}\n"
      // On the first goal, but only after it was replaced by the second: allowed.
      "    - {shape: cylinder, xy: [4, 0], radius: 0.2, height: 1, appear: 20}\n"
      "    - shape: box\n      xy: [2, 2]\n      size: [0.4, 0.4]\n      height: 1\n"
      "      motion: {waypoints: [[2, 2], [2, -2]], speed: 1, mode: pingpong}\n",
      "timed.yaml");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->obstacles[2].motion->mode, MotionMode::kPingpong);
}

TEST(ScenarioLoader, GoalOnAnObstacleThatAppearsWhileTheGoalIsActiveIsRejected) {
  const Result<Scenario> r = ParseScenario(
      "name: timed\nduration: 30\nrobot: {start: [0, 0, 0]}\n"
      "goals: [{time: 0, pose: [4, 0, 0]}, {time: 20, pose: [0, 4, 1.5]}]\n"
      "world:\n  obstacles:\n"
      "    - {shape: cylinder, xy: [4.4, 0], radius: 0.2, height: 1, appear: 10}\n",
      "timed.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("timed.yaml:4: goals[0].pose:"), std::string::npos) << r.error();
}

TEST(ScenarioLoader, FootprintNearAWallIsRejected) {
  const Result<Scenario> r = ParseScenario(
      "name: walls\nduration: 30\nworld: {walls: [[0, 0], [5, 5]]}\nrobot: {start: [0.2, 2, 0]}\n"
      "goals: [{time: 0, pose: [4, 4, 0]}]\n",
      "walls.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("walls.yaml:4: robot.start: the robot footprint"), std::string::npos)
      << r.error();
}

TEST(ScenarioFiles, EveryFileInScenariosLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ScenarioDir())) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const Result<Scenario> r = LoadScenario(entry.path().string());
    EXPECT_TRUE(r.ok()) << r.error();
    if (r.ok()) {
      EXPECT_EQ(r->name, entry.path().stem().string());  // name = file name
    }
  }
  EXPECT_GE(count, 4);
}

int CountDynamic(const Scenario& s) {
  int n = 0;
  for (const Obstacle& o : s.obstacles) n += o.is_dynamic() ? 1 : 0;
  return n;
}

TEST(PaperScenarios, SimStaticIsASixMetreRoomWithNineCylindersAndTwoGoals) {
  const Scenario s = LoadOrDie("paper_sim_static.yaml");
  ASSERT_TRUE(s.walls.has_value());
  EXPECT_EQ(s.walls->max - s.walls->min, Eigen::Vector2d(6.0, 6.0));
  ASSERT_EQ(s.obstacles.size(), 9u);
  for (const Obstacle& o : s.obstacles) {
    EXPECT_EQ(o.shape, ObstacleShape::kCylinder);
    EXPECT_EQ(o.radius, 0.15);
    EXPECT_FALSE(o.is_dynamic());
  }
  ASSERT_EQ(s.goals.size(), 2u);
  EXPECT_GT(s.goals[1].time, 0.0);  // the second goal comes mid-run
  EXPECT_LT(s.goals[1].time, s.duration);
}

TEST(PaperScenarios, SimDynamicBlocksThePathAtSixSeconds) {
  const Scenario s = LoadOrDie("paper_sim_dynamic.yaml");
  ASSERT_EQ(s.obstacles.size(), 10u);
  ASSERT_EQ(CountDynamic(s), 1);
  const Obstacle& dyn = s.obstacles.back();
  const ObstacleState before = StateAt(dyn, 5.0);
  const ObstacleState at = StateAt(dyn, 6.0);
  EXPECT_GT(std::hypot(before.vx, before.vy), 0.0);  // still moving in
  EXPECT_TRUE(at.present);
  EXPECT_EQ(at.vx, 0.0);                               // arrived and stays
  EXPECT_EQ(at.vy, 0.0);
  // It stops on the start-goal diagonal's corridor, between two static cylinders.
  EXPECT_NEAR(at.x, 2.25, 1e-12);
  EXPECT_NEAR(at.y, 2.5, 1e-12);
}

bool SegmentHitsBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Obstacle& box) {
  // Brute force: dense samples along the segment (boxes here are axis-aligned, yaw 0).
  for (int i = 0; i <= 2000; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (i / 2000.0);
    if (std::abs(p.x() - box.xy.x()) <= 0.5 * box.size.x() &&
        std::abs(p.y() - box.xy.y()) <= 0.5 * box.size.y()) {
      return true;
    }
  }
  return false;
}

TEST(PaperScenarios, HwRoomsHoldTheTwoBoxes) {
  for (const char* file : {"paper_hw_static.yaml", "paper_hw_dynamic.yaml"}) {
    SCOPED_TRACE(file);
    const Scenario s = LoadOrDie(file);
    ASSERT_TRUE(s.walls.has_value());
    EXPECT_EQ(s.walls->max - s.walls->min, Eigen::Vector2d(10.0, 8.0));
    ASSERT_EQ(s.obstacles.size(), 2u);
    EXPECT_EQ(s.obstacles[0].size, Eigen::Vector2d(0.5, 1.0));
    EXPECT_EQ(s.obstacles[1].size, Eigen::Vector2d(1.0, 0.5));
  }
}

TEST(PaperScenarios, HwDynamicBoxHidesBehindTheFirstThenCrossesAndRests) {
  const Scenario s = LoadOrDie("paper_hw_dynamic.yaml");
  ASSERT_EQ(CountDynamic(s), 1);
  const Obstacle& a = s.obstacles[0];
  const Obstacle& b = s.obstacles[1];
  ASSERT_TRUE(b.is_dynamic());
  const Eigen::Vector2d eye(s.robot.start.x, s.robot.start.y);
  // Until t = 6 s every corner of B is behind A as seen from the start.
  for (double t : {0.0, 3.0, 5.99}) {
    const ObstacleState st = StateAt(b, t);
    EXPECT_EQ(st.vx, 0.0);
    EXPECT_EQ(st.vy, 0.0);
    for (double sx : {-0.5, 0.5}) {
      for (double sy : {-0.5, 0.5}) {
        const Eigen::Vector2d corner(st.x + sx * b.size.x(), st.y + sy * b.size.y());
        EXPECT_TRUE(SegmentHitsBox(eye, corner, a)) << "t " << t;
      }
    }
  }
  EXPECT_GT(std::hypot(StateAt(b, 10.0).vx, StateAt(b, 10.0).vy), 0.0);  // crossing
  const ObstacleState rest = StateAt(b, 15.0);
  EXPECT_EQ(rest.vx, 0.0);  // at rest from t = 15 s
  EXPECT_EQ(rest.vy, 0.0);
  EXPECT_NE(Eigen::Vector2d(rest.x, rest.y), b.xy);
  EXPECT_GT(a.height, b.height);  // taller A hides B from the torso LiDAR too
}

}  // namespace
}  // namespace bipednav::sim
