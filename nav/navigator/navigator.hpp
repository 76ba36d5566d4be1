// The navigator: the paper's whole pipeline behind one object, free of MuJoCo and I/O.
//   LiDAR sweeps → LOAM (10 Hz) → pose fixes          (or ground-truth fixes)
//   depth frames → filters + RANSAC → observations    (placed with the pose of their time)
//   Tick(now):   global map at 2 Hz → D* Lite changes; local map at 10 Hz;
//                Executive: D* Lite at 5 Hz, TEB at 10 Hz, recovery, goal checks.
// Frame: the odometry frame, which the caller anchors by the initial base pose (give the start
// pose in the world to work in world coordinates, as bipednav run does). Each stage's duration is
// measured on a monotonic clock and handed out with TakeTimings() (no logging in here).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "nav/executive/executive.hpp"
#include "nav/navigator/costmap_free_space.hpp"
#include "nav/navigator/dstar_global_planner.hpp"
#include "nav/navigator/loam_fix_gate.hpp"
#include "nav/navigator/navigator_config.hpp"
#include "nav/navigator/pose_tracker.hpp"
#include "nav/navigator/teb_local_planner.hpp"

namespace bipednav::nav {

struct StageTiming {
  std::string stage;  // sensor pipeline stage name (metrics timing_ms keys)
  double ms = 0.0;
};

class Navigator {
 public:
  static Result<std::unique_ptr<Navigator>> Create(const NavigatorConfig& config,
                                                   const Eigen::Isometry3d& initial_base_in_odom, double start_time);

  /// Replaces the goal (preemption); odometry frame.
  bool SetGoal(const Pose2D& goal, double xy_tolerance, double yaw_tolerance);
  /// A completed LiDAR sweep: LOAM odometry (source loam) and the optional LiDAR map source.
  void AddLidarSweep(const LidarSweep& sweep);
  /// Depth frames captured now: filtered, segmented and buffered for both maps.
  void AddDepthFrames(const std::vector<DepthCloud>& frames);
  /// A ground-truth base pose (used when the localisation source is ground_truth).
  void SetGroundTruth(const Eigen::Isometry3d& base_in_odom, double stamp);
  /// Runs the maps and the executive at sim time `now` with the measured body velocity.
  ExecutiveOutput Tick(double now, const Twist2D& measured_velocity);

  /// Stage timings since the last call.
  std::vector<StageTiming> TakeTimings();

  Pose2D EstimatedPose() const { return tracker_.pose2d(); }
  const Eigen::Isometry3d& EstimatedBase() const { return tracker_.base_in_odom(); }
  const Executive& executive() const { return executive_; }
  const mapping::MapBuilder& maps() const { return maps_; }
  const planning::TebPlan& local_plan() const { return local_->last_plan(); }
  const planning::PlanResult& global_plan() const { return global_->last_result(); }
  int degenerate_sweeps() const { return degenerate_sweeps_; }
  /// LOAM fixes rejected as jumps (loam_fix_gate.hpp).
  int rejected_loam_fixes() const { return loam_gate_.rejected(); }
  const std::string& last_degeneracy_reason() const { return degeneracy_reason_; }
  const NavigatorConfig& config() const { return config_; }

 private:
  Navigator(const NavigatorConfig& c, mapping::MapBuilder maps, odometry::LidarOdometry loam,
            std::shared_ptr<DStarGlobalPlanner> global, std::shared_ptr<TebLocalPlanner> local,
            std::shared_ptr<CostmapFreeSpace> free_space, Executive exec, const Eigen::Isometry3d& start, double t);
  void Time(const char* stage, double ms) { timings_.push_back(StageTiming{stage, ms}); }

  NavigatorConfig config_;
  mapping::MapBuilder maps_;
  odometry::LidarOdometry loam_;
  std::shared_ptr<DStarGlobalPlanner> global_;
  std::shared_ptr<TebLocalPlanner> local_;
  std::shared_ptr<CostmapFreeSpace> free_space_;
  Executive executive_;
  PoseTracker tracker_;
  LoamFixGate loam_gate_;
  Twist2D last_velocity_;
  long global_updates_ = 0, local_updates_ = 0;
  bool force_global_update_ = false;
  double start_time_ = 0.0;
  int degenerate_sweeps_ = 0;
  std::string degeneracy_reason_;
  std::vector<StageTiming> timings_;
};

}  // namespace bipednav::nav
