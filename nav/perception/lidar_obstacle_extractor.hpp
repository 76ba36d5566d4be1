// LiDAR sweep → obstacle points for the costmaps (the optional extra source; the paper's
// conclusion names the camera-only setup's side blind spots as a limitation).
//
// Every return is transformed into the odometry frame with one pose,
//   p_odom = base_in_odom * sweep.sensor_to_base * p,
// i.e. the sweep's motion skew is ignored (at walking speed and 10 Hz it is < 0.1 m; pass the
// pose at mid-sweep for the least error). Returns closer than min_range (hits on the robot) or
// farther than max_range are dropped. Of the rest, relative to the expected ground height ground_z:
//   obstacle: ground_z + min_obstacle_height <= z <= max_obstacle_height
//   ground:   z < ground_z + min_obstacle_height (used by the maps to clear free space)
//   dropped:  z > max_obstacle_height (above the robot)
#pragma once

#include <Eigen/Geometry>
#include <cstddef>

#include "nav/common/result.hpp"
#include "nav/common/sensor_data.hpp"
#include "nav/perception/point_types.hpp"

namespace bipednav::perception {

struct LidarObstacleConfig {
  double min_range = 0.4;             // m, from the sensor origin
  double max_range = 8.0;             // m, from the sensor origin
  double ground_z = 0.0;              // m, expected ground height, odometry frame
  double min_obstacle_height = 0.10;  // m above ground_z: lower returns are ground
  double max_obstacle_height = 1.8;   // m, odometry frame: higher returns are dropped
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const LidarObstacleConfig& config);

struct LidarObstacles {
  PointList obstacles;                           // odometry frame
  PointList ground;                              // odometry frame
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  // sensor origin, odometry frame
  std::size_t points_in = 0;
};

class LidarObstacleExtractor {
 public:
  /// Validates 0 <= min_range < max_range, min_obstacle_height > 0 and
  /// ground_z + min_obstacle_height < max_obstacle_height.
  static Result<LidarObstacleExtractor> Create(const LidarObstacleConfig& config);

  LidarObstacles Extract(const LidarSweep& sweep, const Eigen::Isometry3d& base_in_odom) const;

  const LidarObstacleConfig& config() const { return config_; }

 private:
  explicit LidarObstacleExtractor(const LidarObstacleConfig& config) : config_(config) {}
  LidarObstacleConfig config_;
};

}  // namespace bipednav::perception
