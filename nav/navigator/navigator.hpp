// The navigator: the paper's whole pipeline behind one object, free of MuJoCo and I/O.
// Step(inputs), once per control cycle:
//   odometry + LiDAR sweep → localiser (proprioception fused with degeneracy-aware LOAM,
//                            nav/localization/localizer.hpp)   (or the ground-truth pose)
//   LiDAR sweep            → tracked moving obstacles (and LiDAR map points if enabled)
//   depth frames           → filters + RANSAC → observations  (placed with the pose of their time)
//   global map at 2 Hz → D* Lite changes; local map at 10 Hz;
//   Executive: D* Lite at 5 Hz, TEB at 10 Hz, recovery, goal checks.
// Frame: the odometry frame, which the caller anchors by the initial base pose (give the start
// pose in the world to work in world coordinates, as bipednav run does). Each stage that runs is
// timed by a StageTimer (nav/common/stage_timer.hpp) into the navigator's list, handed out with
// TakeTimings() (no logging in here): odometry (LOAM, on sweeps), lidar_obstacles, filtering,
// segmentation, global_costmap, local_costmap, global_planner, local_planner.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "nav/common/planar_projection.hpp"
#include "nav/common/stage_timer.hpp"
#include "nav/executive/executive.hpp"
#include "nav/navigator/costmap_free_space.hpp"
#include "nav/navigator/dstar_global_planner.hpp"
#include "nav/navigator/navigator_config.hpp"
#include "nav/navigator/teb_local_planner.hpp"

namespace bipednav::nav {

/// One control cycle's inputs: views that need to stay valid only during Step().
struct NavigatorInputs {
  double now = 0.0;                                // s, sim time at the end of the cycle
  ProprioceptiveOdometry odometry;                 // the robot's own odometry over the cycle
  const LidarSweep* lidar = nullptr;               // a sweep completed in this cycle, or null
  const std::vector<DepthCloud>* depth = nullptr;  // depth frames captured now, or null
  // The true base pose, read only when the localisation source is ground_truth.
  const Eigen::Isometry3d* true_base = nullptr;
};

class Navigator {
 public:
  static Result<std::unique_ptr<Navigator>> Create(const NavigatorConfig& config,
                                                   const Eigen::Isometry3d& initial_base_in_odom, double start_time);

  /// Replaces the goal (preemption); odometry frame.
  bool SetGoal(const Pose2D& goal, double xy_tolerance, double yaw_tolerance);
  /// One control cycle: localisation, sensor frames into the maps, maps and executive.
  ExecutiveOutput Step(const NavigatorInputs& inputs);

  /// Stage timings since the last call, in the order the stages ran.
  StageTimings TakeTimings();

  Pose2D EstimatedPose() const { return ToPose2D(base_); }
  const Eigen::Isometry3d& EstimatedBase() const { return base_; }
  /// The same run dead-reckoned on proprioception alone (for comparison).
  Pose2D OdometryOnlyPose() const { return localizer_.OdometryOnlyPose(); }
  const localization::Localizer& localizer() const { return localizer_; }
  /// The last LiDAR sweep's localisation report.
  const localization::SweepReport& last_sweep_report() const { return last_sweep_; }
  const Executive& executive() const { return executive_; }
  const mapping::MapBuilder& maps() const { return maps_; }
  const planning::TebPlan& local_plan() const { return local_->last_plan(); }
  const NavigatorConfig& config() const { return config_; }

 private:
  Navigator(const NavigatorConfig& c, mapping::MapBuilder maps, localization::Localizer localizer,
            std::shared_ptr<DStarGlobalPlanner> global, std::shared_ptr<TebLocalPlanner> local, Executive exec,
            const Eigen::Isometry3d& start, double t);

  NavigatorConfig config_;
  mapping::MapBuilder maps_;
  localization::Localizer localizer_;
  std::shared_ptr<DStarGlobalPlanner> global_;
  std::shared_ptr<TebLocalPlanner> local_;
  Executive executive_;
  Eigen::Isometry3d base_;  // the navigator's base pose (localiser or ground truth), odometry frame
  localization::SweepReport last_sweep_;
  long global_updates_ = 0, local_updates_ = 0;
  bool force_global_update_ = false;
  double start_time_ = 0.0;
  StageTimings timings_;
};

}  // namespace bipednav::nav
