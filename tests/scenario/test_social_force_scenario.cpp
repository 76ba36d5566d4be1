// Scenario contract of reactive pedestrians: `motion: {model: social_force, goal, desired_speed}`
// with optional start, relaxation_time, max_speed, fluctuation; `model: waypoints` is the default.
#include <gtest/gtest.h>

#include "sim/scenario/scenario_loader.hpp"

namespace bipednav::sim {
namespace {

Result<Scenario> WithPedestrian(const std::string& obstacle) {
  return ParseScenario("name: sf\nduration: 30\nrobot: {start: [0, 0, 0]}\ngoals: [{pose: [6, 0, 0]}]\n"
                       "world:\n  obstacles:\n    - " + obstacle + "\n",
                       "sf.yaml");
}

TEST(SocialForceScenario, LoadsWithDefaultsAndOptionalKeys) {
  Result<Scenario> r = WithPedestrian(
      "{shape: cylinder, xy: [3, -2], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [3, 4], desired_speed: 1.2}}");
  ASSERT_TRUE(r.ok()) << r.error();
  const Obstacle& o = r->obstacles[0];
  ASSERT_TRUE(o.social_force.has_value());
  EXPECT_FALSE(o.motion.has_value());
  EXPECT_TRUE(o.is_dynamic());
  EXPECT_EQ(o.social_force->goal, Eigen::Vector2d(3, 4));
  EXPECT_EQ(o.social_force->desired_speed, 1.2);
  EXPECT_EQ(o.social_force->start, 0.0);
  EXPECT_EQ(o.social_force->relaxation_time, 0.5);
  EXPECT_EQ(o.social_force->max_speed, 0.0);
  EXPECT_EQ(o.social_force->fluctuation, 0.1);
  r = WithPedestrian(
      "{shape: cylinder, xy: [3, -2], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [3, 4], "
      "desired_speed: 1.0, start: 2, relaxation_time: 0.8, max_speed: 1.5, fluctuation: 0}}");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->obstacles[0].social_force->start, 2.0);
  EXPECT_EQ(r->obstacles[0].social_force->relaxation_time, 0.8);
  EXPECT_EQ(r->obstacles[0].social_force->max_speed, 1.5);
  EXPECT_EQ(r->obstacles[0].social_force->fluctuation, 0.0);
  // The default model is waypoints, and it may be named.
  r = WithPedestrian("{shape: cylinder, radius: 0.25, height: 1.7, motion: {model: waypoints, waypoints: [[3, -2], [3, 4]], speed: 0.5}}");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r->obstacles[0].motion.has_value());
}

TEST(SocialForceScenario, BadKeysAreErrorsNamingKeyAndLine) {
  struct Case {
    const char* obstacle;
    const char* message;
  };
  const Case cases[] = {
      {"{shape: cylinder, xy: [3, -2], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [3, 4], desired_speed: 1, speed: 1}}",
       "sf.yaml:7: world.obstacles[0].motion.speed: unknown key"},
      {"{shape: cylinder, xy: [3, -2], radius: 0.25, height: 1.7, motion: {model: social_force, desired_speed: 1}}",
       "world.obstacles[0].motion.goal: required key missing"},
      {"{shape: cylinder, xy: [3, -2], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [3, 4]}}",
       "world.obstacles[0].motion.desired_speed: required key missing"},
      {"{shape: cylinder, radius: 0.25, height: 1.7, motion: {model: social_force, goal: [3, 4], desired_speed: 1}}",
       "world.obstacles[0].xy: required key missing"},
      {"{shape: box, xy: [3, -2], size: [0.5, 0.5], height: 1.7, motion: {model: social_force, goal: [3, 4], desired_speed: 1}}",
       "a social_force pedestrian must be a cylinder"},
      {"{shape: cylinder, xy: [3, -2], radius: 0.25, height: 1.7, motion: {model: social_force, goal: [3, 4], desired_speed: 1, max_speed: 0.5}}",
       "world.obstacles[0].motion.max_speed: must be >= desired_speed"},
      {"{shape: cylinder, xy: [3, -2], radius: 0.25, height: 1.7, motion: {model: crowd, waypoints: [[3, -2]], speed: 1}}",
       "world.obstacles[0].motion.model:"},
  };
  for (const Case& c : cases) {
    const Result<Scenario> r = WithPedestrian(c.obstacle);
    ASSERT_FALSE(r.ok()) << c.obstacle;
    EXPECT_NE(r.error().find(c.message), std::string::npos) << r.error();
  }
}

}  // namespace
}  // namespace bipednav::sim
