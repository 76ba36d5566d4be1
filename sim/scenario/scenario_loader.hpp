// Loading and strict validation of scenario files (docs/scenario-format.md).
//
// Rejected, each with `FILE:LINE: KEY.PATH: what is wrong` (all problems found, one per line):
// - a path that is not a regular file (a FIFO or device is refused without reading it), a file
//   over kMaxScenarioFileBytes;
// - YAML syntax errors; YAML over the limits of sim/input/bounded_yaml.hpp (nesting, size, alias
//   expansion, alias cycles, non-scalar keys, unknown tags, a second document), checked before
//   any node is built; a top level that is not a map;
// - unknown or duplicated keys at every level (inside `nav` and `sensors` only their being maps is
//   checked here; their keys are checked by the parameter sets that consume them);
// - missing required keys: name, duration, robot, robot.start, goals, goals[i].pose,
//   obstacles[i].shape, .height, .radius (cylinder), .size (box), .xy (unless motion is given),
//   motion.waypoints, motion.speed;
// - wrong types (a quoted string or text where a number is expected, a tag that contradicts the
//   type such as `!!str 90` for a number, a scalar where a list or map is expected), lists of the
//   wrong length (xy 2, pose 3, walls 2 x 2), NaN or infinite numbers;
// - values outside the limits of scenario.hpp: positions, sizes, radii, heights and the xy
//   tolerance within kWorldBound (1000 m), yaws within kAngleBound, duration <= kMaxDuration,
//   times <= kTimeBound, speeds <= kMaxSpeed, at most kMaxObstacles obstacles, kMaxGoals goals,
//   kMaxWaypoints waypoints per obstacle, names of kMaxNameChars;
// - name not matching [a-z0-9_]+; seed not a non-negative integer;
// - zero or negative duration, radius, size, height, speed, tolerances; negative appear, motion
//   start or goal time; vanish <= appear; walls with min >= max; an unknown shape, mode or
//   controller; radius on a box, size or yaw on a cylinder;
// - motion with an `xy` that differs from waypoints[0] (omit xy, or repeat the first waypoint);
// - goals: an empty list, times that decrease, a time >= duration;
// - the robot footprint (disc of kRobotFootprintRadius) at the start pose overlapping an obstacle
//   present at t = 0 (dynamic ones at their t = 0 position) or crossing the walls;
// - a goal outside the walls, or whose footprint crosses the walls or overlaps a static obstacle
//   present at some time while that goal is active ([goal time, next goal time or duration)).
// Footprint/geometry checks run only once the file is structurally valid.
// Optional containers written with nothing after the key (`world:`, `obstacles:`, `nav:`,
// `sensors:`) count as empty.
#pragma once

#include <string>

#include "nav/common/result.hpp"
#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

/// Reads and validates a scenario file. Errors name `path` as the file.
Result<Scenario> LoadScenario(const std::string& path);

/// Parses and validates scenario YAML text; `source_name` stands for the file in messages and
/// is stored in Scenario::source.
Result<Scenario> ParseScenario(const std::string& yaml_text, const std::string& source_name);

}  // namespace bipednav::sim
