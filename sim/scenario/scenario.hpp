// Scenario: the in-memory form of a scenario file (docs/scenario-format.md, a contract), and its
// loader.
//
// Units: metres, seconds, radians. Frame: world, x forward / y left / z up (REP-103).
// The struct mirrors the file one-to-one; defaults below are the file's defaults. A Scenario
// returned by LoadScenario()/ParseScenario() has passed strict validation
// (see scenario_loader.hpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "nav/common/pose2d.hpp"

namespace bipednav::sim {

/// Input limits: a file outside them is refused (exit 2, naming the key and the line), so no
/// value can make the run meaningless (a pose at 1e15 m can no longer move in doubles) or
/// endless. The YAML itself is bounded too (sim/input/bounded_yaml.hpp: depth 16, 100 000 nodes
/// after alias expansion, 10 000 characters per value).
inline constexpr std::size_t kMaxScenarioFileBytes = 1u << 20;  // 1 MiB
inline constexpr double kWorldBound = 1000.0;   // m: |x|, |y| of every position, sizes, radii, heights
inline constexpr double kAngleBound = 100.0;    // rad: |yaw| of poses, the yaw tolerance
inline constexpr double kMaxDuration = 86400.0; // s: one day of sim time
inline constexpr double kTimeBound = 1e9;       // s: appear, vanish, motion start
inline constexpr double kMaxSpeed = 100.0;      // m/s: dynamic obstacles
inline constexpr std::size_t kMaxObstacles = 1000;
inline constexpr std::size_t kMaxGoals = 1000;
inline constexpr std::size_t kMaxWaypoints = 1000;    // per obstacle
inline constexpr std::size_t kMaxNameChars = 128;
inline constexpr std::size_t kMaxDescriptionChars = 10000;

/// Radius (m) of the disc that stands for the robot's footprint when a scenario is validated:
/// the start pose and every goal must keep this disc clear of obstacles and inside the walls.
inline constexpr double kRobotFootprintRadius = 0.3;

/// `world.walls`: an axis-aligned rectangular room, min corner and max corner (min < max).
struct Walls {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  // m, world frame
  Eigen::Vector2d max = Eigen::Vector2d::Zero();  // m, world frame
};

enum class ObstacleShape { kCylinder, kBox };

/// `motion.mode`: what a dynamic obstacle does when it reaches its last waypoint.
enum class MotionMode {
  kOnce,      // stops at the last waypoint
  kLoop,      // drives the closing segment back to the first waypoint and repeats
  kPingpong,  // reverses along the polyline at each end
};

/// `world.obstacles[i].motion`: a dynamic obstacle (a mocap body in the world).
struct ObstacleMotion {
  std::vector<Eigen::Vector2d> waypoints;  // ≥ 1, world frame (m); waypoints[0] = start position
  double speed = 0.0;                      // m/s along the polyline, > 0 (required)
  double start = 0.0;                      // s; waits at waypoints[0] until then (default 0)
  MotionMode mode = MotionMode::kOnce;     // default once
};

/// `world.obstacles[i].motion` with `model: social_force`: a pedestrian that walks from `xy` to
/// `goal` by the Helbing–Molnár social-force model, reacting to the other pedestrians, the walls,
/// the static obstacles and the robot (sim/pedestrians/social_force.hpp), then stands there.
struct SocialForceMotion {
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // m, world frame (required)
  double desired_speed = 0.0;                      // m/s, v0 (required, > 0)
  double start = 0.0;                              // s; stands at xy until then (default 0)
  double relaxation_time = 0.5;                    // s, τ of the driving term (default 0.5)
  double max_speed = 0.0;                          // m/s; 0 (default): 1.3 · desired_speed
  double fluctuation = 0.1;                        // m/s², stddev of the seeded random force
};

/// `world.obstacles[i]`: a vertical cylinder or an upright box standing on the ground.
struct Obstacle {
  ObstacleShape shape = ObstacleShape::kCylinder;
  /// Centre (m). With `motion`, `xy` may be omitted in the file; it then equals (and if given
  /// it must equal) motion->waypoints[0], so `xy` is always the position at t = 0.
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double radius = 0.0;                                   // m, cylinder only (> 0)
  Eigen::Vector2d size = Eigen::Vector2d::Zero();        // m, box only: [sx, sy] in the box frame
  double height = 0.0;                                   // m (> 0)
  double yaw = 0.0;                                      // rad, box only (default 0)
  double appear = 0.0;                                   // s: exists for appear <= t < vanish
  double vanish = std::numeric_limits<double>::infinity();  // s; default never
  std::optional<ObstacleMotion> motion;                  // model waypoints (the default)
  std::optional<SocialForceMotion> social_force;         // model social_force (cylinders only)

  /// Static when neither motion is set.
  bool is_dynamic() const { return motion.has_value() || social_force.has_value(); }
  /// Whether its state depends on time (it moves, appears late or vanishes); otherwise it is the
  /// state at t = 0 for every t >= 0.
  bool changes_over_time() const { return is_dynamic() || appear > 0.0 || std::isfinite(vanish); }
};

enum class ControllerKind { kStandin, kDigit };

/// `robot`.
struct RobotSpec {
  Pose2D start;                                     // required: [x, y, yaw]
  ControllerKind controller = ControllerKind::kStandin;  // standin | digit (default standin)
};

/// `goals[i]`: from `time` on the goal replaces the previous one (preemption).
struct Goal {
  double time = 0.0;  // s, >= 0 (default 0), non-decreasing along the list, < duration
  Pose2D pose;        // [x, y, yaw]
};

/// `success`: a goal counts as reached within these tolerances.
struct SuccessCriteria {
  double xy_tolerance = 0.2;   // m
  double yaw_tolerance = 0.2;  // rad
};

struct Scenario {
  std::string name;         // required, [a-z0-9_]+
  std::string description;  // optional, default empty
  std::uint64_t seed = 0;   // optional, default 0
  double duration = 0.0;    // required: timeout in sim seconds (> 0)
  std::optional<Walls> walls;
  std::vector<Obstacle> obstacles;
  RobotSpec robot;
  std::vector<Goal> goals;  // ≥ 1, sorted by time
  SuccessCriteria success;
  /// `nav` and `sensors`: raw parameter overrides, always maps (empty when absent). Their keys
  /// are validated later against the parameter sets that consume them.
  YAML::Node nav = YAML::Node(YAML::NodeType::Map);
  YAML::Node sensors = YAML::Node(YAML::NodeType::Map);
  std::string source;  // the file name (or source name) the scenario was read from
};

const char* ToString(ObstacleShape shape);
const char* ToString(MotionMode mode);
const char* ToString(ControllerKind kind);

}  // namespace bipednav::sim
