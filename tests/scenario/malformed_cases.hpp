// The malformed scenario files under tests/scenario/malformed/ and what their rejection must say:
// the 1-based line and the key path with the start of the reason. Shared by the loader tests
// and the `bipednav check` tests.
#pragma once

#include <string>
#include <vector>

namespace bipednav::test {

struct MalformedCase {
  std::string file;      // under tests/scenario/malformed/
  int line;              // the line the message must name (0: no line, e.g. a missing top key)
  std::string expected;  // substring after "FILE:LINE: "
};

inline const std::vector<MalformedCase>& MalformedCases() {
  static const std::vector<MalformedCase> kCases = {
      {"alias_bomb.yaml", 12, "nav.a5[0]: the document has more than 100000 nodes once its aliases are expanded"},
      {"alias_cycle_nav.yaml", 6, "nav.x: an alias names the node that contains it (a cycle)"},
      {"beyond_world_bound.yaml", 4, "robot.start[0]: must be in [-1000, 1000] m (the world bound), got 1e+15"},
      {"complex_key.yaml", 8, "nav: keys must be plain names, got a list"},
      {"second_document.yaml", 6, "a second YAML document starts here"},
      {"str_tag_for_number.yaml", 3, "duration: expected a number, got '90' tagged !!str"},
      {"too_many_goals.yaml", 5, "goals: at most 1000 entries, got 1001"},
      {"unknown_tag.yaml", 4, "robot.start: unsupported tag !point"},
      {"appear_after_vanish.yaml", 6, "world.obstacles[0].vanish: must be > appear (5), got 2"},
      {"bad_controller.yaml", 4, "robot.controller: must be one of standin | digit"},
      {"bad_motion_mode.yaml", 12, "world.obstacles[0].motion.mode: must be one of once | loop"},
      {"bad_name.yaml", 2, "name: must match [a-z0-9_]+, got 'Paper-Sim'"},
      {"bad_shape.yaml", 6, "world.obstacles[0].shape: must be one of cylinder | box"},
      {"box_negative_size.yaml", 6, "world.obstacles[0].size: both sides must be > 0"},
      {"box_without_size.yaml", 6, "world.obstacles[0].size: required key missing"},
      {"cylinder_with_size.yaml", 6, "world.obstacles[0].size: only boxes have a size"},
      {"duplicate_key.yaml", 4, "duration: duplicate key"},
      {"empty_goals.yaml", 5, "goals: needs at least one goal"},
      {"goal_after_duration.yaml", 7, "goals[1].time: must be < duration (30), got 45"},
      {"goal_in_obstacle.yaml", 9, "goals[0].pose: the robot footprint (radius 0.3 m)"},
      {"goal_outside_walls.yaml", 9, "goals[1].pose: goal [7, 5] is outside the walls"},
      {"goals_unsorted.yaml", 7, "goals[1].time: goals must be sorted by time"},
      {"infinite_duration.yaml", 3, "duration: must be a finite number, got .inf"},
      {"missing_duration.yaml", 0, "duration: required key missing"},
      {"missing_name.yaml", 0, "name: required key missing"},
      {"missing_robot.yaml", 0, "robot: required key missing"},
      {"missing_start.yaml", 4, "robot.start: required key missing"},
      {"nan_height.yaml", 6, "world.obstacles[0].height: must be a finite number, got .nan"},
      {"nav_not_map.yaml", 6, "nav: expected a map of overrides, got a list"},
      {"negative_goal_time.yaml", 5, "goals[0].time: must be >= 0, got -1"},
      {"negative_radius.yaml", 8, "world.obstacles[2].radius: must be > 0, got -0.1"},
      {"negative_seed.yaml", 3, "seed: expected a non-negative integer"},
      {"no_waypoints.yaml", 9, "world.obstacles[0].motion.waypoints: needs at least one"},
      {"not_a_map.yaml", 2, "expected a scenario (a map of keys), got a list"},
      {"pose_two_numbers.yaml", 5, "goals[0].pose: expected a list of 3 numbers, got a list of 2"},
      {"quoted_number.yaml", 6, "world.obstacles[0].height: expected a number, got the string"},
      {"scalar_for_list.yaml", 6, "world.obstacles[0].xy: expected a list of 2 numbers, got '3.0'"},
      {"start_in_dynamic_obstacle.yaml", 10, "robot.start: the robot footprint (radius 0.3 m)"},
      {"start_in_obstacle.yaml", 7, "robot.start: the robot footprint (radius 0.3 m)"},
      {"syntax_error.yaml", 4, "invalid YAML"},
      {"text_for_number.yaml", 6, "world.obstacles[0].radius: expected a number, got 'wide'"},
      {"unknown_obstacle_key.yaml", 6, "world.obstacles[0].colour: unknown key"},
      {"unknown_top_key.yaml", 4, "localization: unknown key"},
      {"walls_inverted.yaml", 5, "world.walls: min corner must be below max corner"},
      {"walls_one_corner.yaml", 5, "world.walls: expected [[min_x, min_y], [max_x, max_y]]"},
      {"xy_not_first_waypoint.yaml", 7, "world.obstacles[0].xy: must equal the first motion"},
      {"xy_three_numbers.yaml", 6, "world.obstacles[0].xy: expected a list of 2 numbers"},
      {"zero_duration.yaml", 3, "duration: must be > 0, got 0"},
      {"zero_speed.yaml", 9, "world.obstacles[0].motion.speed: must be > 0, got 0"},
      {"zero_tolerance.yaml", 6, "success.xy_tolerance: must be > 0, got 0"},
  };
  return kCases;
}

inline std::string MalformedDir() {
  return std::string(BIPEDNAV_SOURCE_DIR) + "/tests/scenario/malformed";
}

}  // namespace bipednav::test
