// LOAM LiDAR odometry and mapping (Zhang & Singh 2014; paper Sec. II: 10 Hz, Levenberg–Marquardt)
// for one spinning LiDAR (VLP-16 in bipednav), seeded by a motion prior.
//
// Per sweep, Match(sweep, prior):
//   (1) curvature features per ring (feature_extractor.hpp);
//   (2) de-skew into the sweep-end frame with the prior's motion over the sweep (deskew.hpp);
//   (3) scan-to-map registration against the bounded local map (point-to-line / point-to-plane,
//       LM, Cauchy weights), starting from the prior's pose, with degeneracy-aware steps
//       (localizability.hpp): weakly constrained planar directions keep the prior.
// Then Insert(pose) adds the sweep's features to the map at the pose the caller accepted (the
// fused estimate: a bad fix never enters the map).
// The prior plays the part of LOAM's scan-to-scan odometry stage: in LOAM an IMU seeds the
// registration and the de-skew (Sec. VII-A); here the robot's proprioceptive odometry does, and
// scan-to-map runs on every sweep. Process(sweep) is LOAM without proprioception: a
// constant-velocity prior from the last two poses, Match, then Insert at the registered pose.
//
// Frames (poses are "parent_from_child" isometries): the map is kept in the odometry frame O
// (z up, gravity); base_in_odom is the base (pelvis) pose; sensor_to_base the LiDAR's mounting.
// Every estimate refers to the sweep's end time, stamp = sweep.stamp + sweep.period.
#pragma once

#include <limits>
#include <memory>
#include <optional>

#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"
#include "nav/common/sensor_data.hpp"
#include "nav/odometry/correspondences.hpp"
#include "nav/odometry/feature_extractor.hpp"
#include "nav/odometry/feature_map.hpp"
#include "nav/odometry/registration.hpp"

namespace bipednav::odometry {

struct LidarOdometryConfig {
  FeatureExtractorConfig features;
  RegistrationConfig registration;    // scan-to-map: rounds, LM, localizability
  CorrespondenceConfig matching;      // 8 NN within 1 m (LOAM's mapping: 5)
  FeatureMapConfig map;
  double mapping_edge_voxel = 0.1;    // m, downsampling of the sweep's edges for matching and the map
  double mapping_plane_voxel = 0.4;   // m, of its planar points
  bool deskew = true;                 // motion-compensate sweeps with the prior's motion
  // Standard deviation of one unit-weight residual (m): the fix's information is the normal
  // matrix over this squared (LiDAR noise and map error; correlated errors make it conservative).
  double residual_stddev = 0.05;
  // Threads of the feature extraction, the correspondence search and the carving (<= 0: all
  // cores). Any count gives the same result (each ring, point and map point is computed on its
  // own and gathered in order).
  int threads = 0;
  // Process() only: the base pose at the end of the first sweep.
  Eigen::Isometry3d initial_base_in_odom = Eigen::Isometry3d::Identity();
};

/// Ok, or an error naming the first bad field (what Create checks, its parts included).
Result<void> Validate(const LidarOdometryConfig& config);

/// What the caller predicts for a sweep (from proprioception, or a motion model).
struct MotionPrior {
  Eigen::Isometry3d base_in_odom = Eigen::Isometry3d::Identity();  // base pose at the sweep's end
  // Base motion over the sweep: the base pose at the sweep's end in the base frame at its first
  // firing (de-skew; constant velocity within the sweep).
  Eigen::Isometry3d base_motion = Eigen::Isometry3d::Identity();
  // Height of the ground under the robot (odometry frame), which map carving spares; NaN:
  // unknown (only map points above the sensor may be carved).
  double ground_z = std::numeric_limits<double>::quiet_NaN();
};

/// The outcome of one sweep's registration.
struct ScanMatch {
  double stamp = 0.0;         // s, end of the sweep
  bool registered = false;    // false: the map is empty (first sweep) or too few correspondences
  Eigen::Isometry3d base_in_odom = Eigen::Isometry3d::Identity();  // the prior where not registered
  // Information of the registered planar base pose (x, y in m, yaw in rad; odometry frame):
  // weak directions removed, so it is singular where the scene does not constrain the robot.
  Eigen::Matrix3d planar_information = Eigen::Matrix3d::Zero();
  Localizability localizability;
  std::string weak_directions;  // DescribeWeakDirections in the odometry frame, "" when none
  int lines = 0, planes = 0;    // correspondences used
  int sharp = 0, flat = 0, less_sharp = 0, less_flat = 0;  // feature counts
  std::size_t map_edges = 0, map_planes = 0;               // local map size (before this sweep)
};

class LidarOdometry {
 public:
  static Result<LidarOdometry> Create(const LidarOdometryConfig& config);

  /// Features, de-skew and scan-to-map registration of one sweep (sweeps in time order).
  ScanMatch Match(const LidarSweep& sweep, const MotionPrior& prior);
  /// Adds the last matched sweep to the map with the base at `base_in_odom` (its end time),
  /// first carving the map points it saw through (local_map.hpp). Returns the points carved.
  std::size_t Insert(const Eigen::Isometry3d& base_in_odom);
  /// LOAM alone: constant-velocity prior, Match, Insert at the registered pose.
  ScanMatch Process(const LidarSweep& sweep);

  const FeatureMap& map() const { return map_; }
  const LidarOdometryConfig& config() const { return config_; }

 private:
  LidarOdometry(const LidarOdometryConfig& c, FeatureExtractor fe, FeatureMap map)
      : config_(c), extractor_(std::move(fe)), map_(std::move(map)), pool_(std::make_unique<ParallelFor>(c.threads)) {}
  // The planar information of the base pose from the registration's planar information.
  Eigen::Matrix3d BasePlanarInformation(const Localizability& l, const Eigen::Isometry3d& lidar_in_odom) const;

  LidarOdometryConfig config_;
  FeatureExtractor extractor_;
  FeatureMap map_;
  std::unique_ptr<ParallelFor> pool_;  // (a pointer: the pool cannot move, the odometry can)
  Eigen::Isometry3d sensor_to_base_ = Eigen::Isometry3d::Identity();
  FeatureCloud pending_edges_, pending_planes_;  // last matched sweep, sweep-end LiDAR frame
  std::optional<RangeImage> pending_image_;       // its range image (for carving)
  double pending_ground_z_ = 0.0;
  double pending_stamp_ = 0.0;
  bool pending_ = false;
  // Process() only: the last two inserted poses and stamps.
  std::optional<Eigen::Isometry3d> last_pose_, previous_pose_;
  double last_stamp_ = 0.0, previous_stamp_ = 0.0;
};

}  // namespace bipednav::odometry
