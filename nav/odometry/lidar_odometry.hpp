// LOAM LiDAR odometry and mapping (Zhang & Singh 2014; paper Sec. II: 10 Hz, Levenberg–Marquardt,
// map origin at the initial LiDAR pose) for one spinning LiDAR (VLP-16 in bipednav).
//
// Per sweep: (1) curvature features per ring (feature_extractor.hpp); (2) de-skew into the
// sweep-end frame with the constant-velocity motion (deskew.hpp); (3) scan-to-scan registration
// against the previous sweep (point-to-line / point-to-plane, LM, Cauchy weights); (4) every
// `mapping_interval`-th sweep, scan-to-map refinement against the bounded local map, and map
// insertion (the map starts with the second sweep, the first one's motion being unknown);
// (5) outputs.
//
// Frames and timing (all poses are "parent_from_child" isometries):
//   origin  L0: the LiDAR frame at the END of the first sweep (LOAM's map origin).
//   odom    O : the frame in which the base starts at `initial_base_in_odom` (default identity:
//               odom = the initial base/pelvis frame; Digit starts upright, so z is ~up and the
//               2-D pose is taken directly in it). Pass the start pose (e.g. the scenario's
//               [x, y, yaw] at pelvis height) to get the outputs in the world frame instead.
//   base_in_odom = initial_base_in_odom * S * lidar_in_origin * S^-1, S = sensor_to_base of
//               the first sweep (constant extrinsics assumed).
//   Every estimate refers to the sweep's end time, stamp = sweep.stamp + sweep.period.
#pragma once

#include <optional>

#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"
#include "nav/common/sensor_data.hpp"
#include "nav/odometry/correspondences.hpp"
#include "nav/odometry/feature_extractor.hpp"
#include "nav/odometry/local_map.hpp"
#include "nav/odometry/registration.hpp"

namespace bipednav::odometry {

/// Registration defaults with two correspondence rounds (consecutive sweeps start close).
inline RegistrationConfig FastRegistration() {
  RegistrationConfig c;
  c.max_rounds = 2;
  return c;
}

struct LidarOdometryConfig {
  FeatureExtractorConfig features;
  RegistrationConfig scan_to_scan = FastRegistration();  // LOAM odometry step: 2 rounds
  CorrespondenceConfig scan_to_scan_matching = {0.5, 2.0, 5, 2, 3.0, 0.02, 0.02};
  RegistrationConfig scan_to_map;             // LOAM mapping step
  CorrespondenceConfig scan_to_map_matching;  // defaults: 8 NN within 1 m (LOAM's mapping: 5)
  LocalMapConfig map;
  int mapping_interval = 3;            // scan-to-map every N-th sweep (1 = every sweep)
  double mapping_edge_voxel = 0.1;     // m, downsampling of the sweep's edges for mapping
  double mapping_plane_voxel = 0.3;    // m, of its planar points
  bool deskew = true;                  // motion-compensate sweeps
  bool redeskew = false;               // re-de-skew with the scan-to-scan estimate and re-register
  // Plausibility gates (a walking robot cannot change its velocity by metres per second within
  // one sweep): a scan-to-scan motion farther than this from the constant-velocity prediction
  // is replaced by the prediction, and a scan-to-map correction larger than this is rejected
  // (the pose keeps the scan-to-scan estimate and the sweep is not inserted into the map).
  // Off in this struct's defaults; ForestOdometry() enables them (the navigator runs it).
  double max_motion_deviation = 1e9;             // m per sweep interval (forest: 0.15)
  double max_motion_deviation_rotation = 1e9;    // rad per sweep interval (forest: 0.15)
  double max_mapping_correction = 1e9;           // m, never two rejections in a row (forest: 0.5)
  double max_mapping_correction_rotation = 1e9;  // rad (forest: 0.3)
  // Motion model (constant velocity, prediction and de-skew of the next sweep): the scan-to-scan
  // motion times the sweep's scan-to-map correction clamped to this size. 0 = scan-to-scan only;
  // unbounded = the whole sweep motion (before: a 1.4 m scan-to-map jump in a forest was replayed
  // as velocity, fed back, and the estimate ran away).
  double motion_model_max_correction = 1e9;           // m (forest: 0)
  double motion_model_max_correction_rotation = 1e9;  // rad (forest: 0)
  Eigen::Isometry3d initial_base_in_odom = Eigen::Isometry3d::Identity();
};

/// The configuration measured in open forests (tests/integration/loam_in_sim_test.cpp): the
/// plausibility gates on, the motion model from the scan-to-scan motion only, and ground returns
/// kept out of the edge candidates. The navigator runs it (nav/navigator/navigator_config.hpp,
/// the closed-loop baselines were made with it); the struct's own defaults keep the original
/// LOAM behaviour for the odometry unit tests.
inline LidarOdometryConfig ForestOdometry() {
  LidarOdometryConfig c;
  c.max_motion_deviation = 0.15;
  c.max_motion_deviation_rotation = 0.15;
  c.max_mapping_correction = 0.5;
  c.max_mapping_correction_rotation = 0.3;
  c.motion_model_max_correction = 0.0;
  c.motion_model_max_correction_rotation = 0.0;
  c.features.ground.enabled = true;
  return c;
}

/// Features of one sweep with the sweep's timing, between the pipeline stages.
struct SweepFeatures {
  double stamp = 0.0;   // s, first firing
  double period = 0.1;  // s
  int num_rings = 16;
  Eigen::Isometry3d sensor_to_base = Eigen::Isometry3d::Identity();
  FeatureSet raw;       // as extracted (each point at its firing time)
  FeatureSet deskewed;  // sweep-end frame (filled by the odometry stage)
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();  // previous-end -> this-end, LiDAR
  Degeneracy odometry_degeneracy;
  bool rejected_motion = false;  // see OdometryEstimate
};

struct OdometryEstimate {
  double stamp = 0.0;  // s, end of the sweep
  Eigen::Isometry3d lidar_in_origin = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d base_in_odom = Eigen::Isometry3d::Identity();
  Pose2D pose2d;       // base x, y (m), yaw (rad) in odom, for the costmaps and planners
  Eigen::Isometry3d sweep_motion = Eigen::Isometry3d::Identity();  // LiDAR, previous-end -> end
  bool mapped = false;        // scan-to-map refined this estimate
  bool rejected_motion = false;   // the scan-to-scan motion failed its gate (prediction used)
  bool rejected_mapping = false;  // the scan-to-map correction failed its gate (not applied)
  Degeneracy degeneracy;      // of the stage that produced the pose (mapping if mapped)
  Degeneracy odometry_degeneracy;
  int sharp = 0, flat = 0, less_sharp = 0, less_flat = 0;  // feature counts
  std::size_t map_edges = 0, map_planes = 0;               // local map size
};

class LidarOdometry {
 public:
  static Result<LidarOdometry> Create(const LidarOdometryConfig& config);

  /// The whole pipeline for one sweep (sweeps in time order).
  OdometryEstimate Process(const LidarSweep& sweep);

  /// The same, stage by stage (for benchmarks): Process = Mapping(Odometry(ExtractFeatures)).
  SweepFeatures ExtractFeatures(const LidarSweep& sweep) const;
  void Odometry(SweepFeatures* sweep);
  OdometryEstimate Mapping(SweepFeatures* sweep);

  bool initialized() const { return initialized_; }
  const LocalMap& map() const { return map_; }
  const LidarOdometryConfig& config() const { return config_; }

 private:
  LidarOdometry(const LidarOdometryConfig& c, FeatureExtractor fe, LocalMap map)
      : config_(c), extractor_(std::move(fe)), map_(std::move(map)) {}
  Eigen::Isometry3d RegisterToPrevious(const SweepFeatures& s, const Eigen::Isometry3d& initial,
                                       Degeneracy* degeneracy) const;
  void Deskew(const Eigen::Isometry3d& motion, SweepFeatures* s) const;

  LidarOdometryConfig config_;
  FeatureExtractor extractor_;
  LocalMap map_;
  bool initialized_ = false;
  bool last_mapping_accepted_ = true;
  long sweep_count_ = 0;
  double last_stamp_ = 0.0;
  double last_dt_ = 0.1;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();         // lidar_in_origin
  Eigen::Isometry3d last_motion_ = Eigen::Isometry3d::Identity();  // scan-to-scan, over last_dt_
  Eigen::Isometry3d sensor_to_base_ = Eigen::Isometry3d::Identity();
  RingIndexedCloud prev_edges_;
  RingIndexedCloud prev_planes_;
};

}  // namespace bipednav::odometry
