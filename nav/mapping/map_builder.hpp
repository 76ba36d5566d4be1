// MapBuilder: the entry point the executive (and the simulator integration tests) call to turn
// sensor frames into the two costmaps. It chains
//   depth clouds → CloudFilter (crop, transform, pass-through, fuse, voxel grid)
//               → RansacGroundSegmenter (ground = free-space rays, obstacles = marks)
//   LiDAR sweep → LidarObstacleExtractor (optional extra map source, off by default as in the paper)
//   obstacle points of one source (LiDAR by default: it sees all around, where the cameras have
//   side blind spots) → MovingObstacleTracker (tracks with velocities, for TEB)
// and buffers one Observation per source for both maps; the caller then runs
// UpdateGlobalMap() at its global map rate (the navigator's global_map_frequency, 2 Hz) and
// UpdateLocalMap() at its local map rate (local_map_frequency, 10 Hz). Everything is in the odometry frame; `base_in_odom` is
// the base (pelvis) pose at the frames' time. Given a StageTimings list, AddSensorFrames times
// its stages into it (nav/common/stage_timer.hpp: filtering, segmentation, lidar_obstacles).
//
// Typical loop:
//   auto mb = mapping::MapBuilder::Create({}).value();
//   mb.AddSensorFrames({front_cloud, rear_cloud}, nullptr_or_&sweep, base_in_odom);
//   MapChange g = mb.UpdateGlobalMap(robot_pose2d);   // → D* Lite
//   mb.UpdateLocalMap(robot_pose2d);                 // → TEB reads mb.local_map().grid()
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"
#include "nav/common/sensor_data.hpp"
#include "nav/common/stage_timer.hpp"
#include "nav/mapping/global_map.hpp"
#include "nav/mapping/local_map.hpp"
#include "nav/perception/cloud_filter.hpp"
#include "nav/perception/lidar_obstacle_extractor.hpp"
#include "nav/perception/moving_obstacle_tracker.hpp"
#include "nav/perception/ransac_ground_segmenter.hpp"

namespace bipednav::mapping {

/// Which sensor's obstacle points feed the moving-obstacle tracker (one source, so that a
/// track's positions come from one viewpoint and one sampling rate).
enum class TrackingSource { kNone, kDepth, kLidar };

struct MapBuilderConfig {
  perception::CloudFilterConfig depth_filter;
  perception::GroundSegmenterConfig ground_segmentation;
  perception::LidarObstacleConfig lidar;
  bool use_depth_cameras = true;  // paper: the depth cameras feed the maps
  bool use_lidar = false;         // extra source (covers the cameras' side blind spots)
  // Not in the paper. kLidar: LiDAR obstacles are extracted for the tracker even when
  // use_lidar is off (they then do not reach the maps); without LiDAR sweeps nothing is tracked.
  TrackingSource tracking_source = TrackingSource::kLidar;
  // The global map leaves out depth obstacle points within (track radius + this margin, m) of a
  // tracked moving obstacle: D* Lite plans on the static world, TEB alone handles the movers
  // (else the global path flips sides around a walking pedestrian at every replan). < 0: off.
  double global_map_mover_margin = 0.15;
  perception::MovingObstacleTrackerConfig tracking;
  GlobalMapConfig global_map;
  LocalMapConfig local_map;
};

/// The height parameters above are odometry-frame z values that assume the floor at z = 0 (an
/// odometry frame anchored on the ground under the robot's start). If the odometry frame sits
/// elsewhere — e.g. LOAM's frame is the initial LiDAR pose, so the floor is at about −1.475 m —
/// this returns `config` with every height parameter shifted by `ground_z` (the floor's z).
MapBuilderConfig WithGroundHeight(MapBuilderConfig config, double ground_z);

/// What one AddSensorFrames() call did.
struct SensorFrameReport {
  perception::FilterStats filter;      // depth clouds (zeros when unused)
  std::size_t ground_points = 0;       // depth points labelled ground
  std::size_t obstacle_points = 0;     // depth points labelled obstacle
  std::size_t below_ground_points = 0; // depth points dropped as below the ground plane
  bool ground_plane_found = false;     // false: the segmenter's fallback rule was used
  std::size_t lidar_obstacle_points = 0;  // extracted for the maps (use_lidar) and/or the tracker
  std::size_t points_on_movers = 0;       // depth obstacle points kept out of the global map
};

class MapBuilder {
 public:
  /// Validates every sub-config (the first error is returned).
  static Result<MapBuilder> Create(const MapBuilderConfig& config);

  /// Processes frames taken at one base pose and buffers the observations for both maps.
  /// `depth` may be empty; `lidar` may be null; each is ignored when its source is switched off.
  /// Each stage that runs appends its duration to `timings` when given.
  SensorFrameReport AddSensorFrames(const std::vector<const DepthCloud*>& depth, const LidarSweep* lidar,
                                    const Eigen::Isometry3d& base_in_odom, StageTimings* timings = nullptr);
  SensorFrameReport AddSensorFrames(const std::vector<DepthCloud>& depth, const LidarSweep* lidar,
                                    const Eigen::Isometry3d& base_in_odom, StageTimings* timings = nullptr);

  /// Buffers an already-built observation for both maps (tests, other sources).
  void AddObservation(const Observation& observation);

  MapChange UpdateGlobalMap(const Pose2D& robot) { return global_.Update(robot); }
  /// The next UpdateGlobalMap() covers this point (a goal beyond the explored map).
  void EnsureGlobalMapCovers(double x, double y) { global_.EnsureCovers(x, y); }
  MapChange UpdateLocalMap(const Pose2D& robot) { return local_.Update(robot); }

  const GlobalMap& global_map() const { return global_; }
  const LocalMap& local_map() const { return local_; }
  /// Tracked obstacles that move (moving_obstacle_tracker.hpp), odometry frame; empty when
  /// tracking is off. Positions are at each track's newest frame stamp.
  std::vector<perception::TrackedObstacle> moving_obstacles() const { return tracker_.Moving(); }
  const MapBuilderConfig& config() const { return config_; }
  /// The newest depth observation as the local map received it (odometry frame: RANSAC's
  /// obstacle points and ground points of the last depth frames); empty before the first.
  const Observation& last_depth_observation() const { return last_depth_; }

  /// Mean of FilterStats::Reduction() over all frames with depth points so far (paper: 91.07 %).
  double average_reduction() const { return frames_ == 0 ? 0.0 : reduction_sum_ / static_cast<double>(frames_); }

 private:
  MapBuilder(const MapBuilderConfig& config, perception::CloudFilter filter,
             perception::RansacGroundSegmenter segmenter, perception::LidarObstacleExtractor lidar,
             perception::MovingObstacleTracker tracker, GlobalMap global, LocalMap local)
      : config_(config), filter_(std::move(filter)), segmenter_(std::move(segmenter)),
        lidar_(std::move(lidar)), tracker_(std::move(tracker)), global_(std::move(global)),
        local_(std::move(local)) {}

  MapBuilderConfig config_;
  perception::CloudFilter filter_;
  perception::RansacGroundSegmenter segmenter_;
  perception::LidarObstacleExtractor lidar_;
  perception::MovingObstacleTracker tracker_;
  GlobalMap global_;
  LocalMap local_;
  Observation last_depth_;
  double reduction_sum_ = 0.0;
  std::size_t frames_ = 0;
};

}  // namespace bipednav::mapping
