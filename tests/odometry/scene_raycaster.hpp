// Analytic test scene and VLP-16-like sweep generator for the odometry tests and benchmarks.
// World frame: x forward, y left, z up, ground at z = 0. Primitives: infinite planes, vertical
// cylinders and yawed boxes (walls are thin boxes); cylinders and boxes may move with a constant
// planar velocity (position at absolute time t = centre + velocity * t).
// A sweep: `columns` firings evenly spread over `period`, azimuth turning clockwise (as a
// Velodyne) from behind the sensor; in each column the rings fire in order 0..rings-1,
// 2.3 us apart. Each return is expressed in the sensor frame at its own firing time (the pose
// comes from `trajectory`, world_from_sensor at absolute time), exactly as bipednav::LidarSweep.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

#include "nav/common/sensor_data.hpp"

namespace bipednav::odometry::testing {

struct ScenePlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
  double offset = 0.0;                               // n.x + offset = 0
};
struct SceneCylinder {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.15, z_min = 0.0, z_max = 1.2;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};
struct SceneBox {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d size = Eigen::Vector2d(0.5, 1.0);  // along the box's x, y
  double yaw = 0.0, z_min = 0.0, z_max = 1.0;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

enum class HitKind : std::uint8_t { kNone, kPlane, kCylinder, kBox };

struct Hit {
  double range = 0.0;
  HitKind kind = HitKind::kNone;
  int index = -1;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

struct Scene {
  std::vector<ScenePlane> planes;
  std::vector<SceneCylinder> cylinders;
  std::vector<SceneBox> boxes;

  /// Nearest hit along origin + s * dir (dir unit), s in (min_range, max_range), at time t.
  Hit Raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t, double min_range,
              double max_range) const;

  /// Ground plane and four walls (thin boxes of the given height) around [min, max].
  static Scene Room(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double wall_height);
  /// The paper's hw room (10 x 8 m) with boxes and cylinders, used by tests and benchmarks.
  static Scene FurnishedRoom();
  /// A 20 x 16 m hall with boxes and cylinders: from its middle the ground is in view all
  /// around (the lowest rings reach it beyond 5.6 m), so all six DoF are observable.
  static Scene Hall();
  /// The paper's sim 1 world as the simulator builds it: walls 1.5 m high around
  /// [-0.5, 6.5]^2 (level with the LiDAR, so the upper rings see nothing) and nine cylinders
  /// r = 0.15 m, 1.2 m high, at 1.5 / 3.0 / 4.5 m.
  static Scene PaperSim1();
};

struct SweepOptions {
  int columns = 1800;
  int rings = 16;
  double period = 0.1;               // s
  double min_elevation_deg = -15.0;
  double max_elevation_deg = 15.0;
  double min_range = 0.3, max_range = 100.0;
  double range_noise_sigma = 0.0;    // m, Gaussian
  std::uint64_t seed = 0;
};

using Trajectory = std::function<Eigen::Isometry3d(double t)>;  // world_from_sensor

/// A sweep starting at `stamp`; `hits` (optional) receives the ground-truth hit of each point.
LidarSweep CastSweep(const Scene& scene, const Trajectory& trajectory, double stamp, const SweepOptions& options,
                     std::vector<Hit>* hits = nullptr);

/// Digit-like walking trajectory of the base (pelvis, 1.0 m above ground) for tests:
/// waypoint-free parametric path with forward speed v (m/s), yaw rate profile, lateral sway
/// (amplitude `sway`, m, at step frequency 1 Hz) and vertical bob (amplitude `bob`, m, 2 Hz).
struct WalkOptions {
  Eigen::Vector3d start = Eigen::Vector3d(0.0, 0.0, 0.0);  // x, y, yaw
  double speed = 0.4;
  std::vector<std::pair<double, double>> yaw_rate;  // (until time s, yaw rate rad/s) segments
  double sway = 0.03, bob = 0.01, roll_pitch = 0.01;  // m, m, rad
  double duration = 60.0;                             // s, precomputed span
};
Trajectory WalkingBaseTrajectory(const WalkOptions& options);

/// VLP-16 mounting on Digit's torso: (0.025, 0, 0.475) m in the base frame.
Eigen::Isometry3d DigitSensorToBase();

/// world_from_sensor = world_from_base * sensor_to_base.
Trajectory SensorTrajectory(const Trajectory& base, const Eigen::Isometry3d& sensor_to_base);

}  // namespace bipednav::odometry::testing
