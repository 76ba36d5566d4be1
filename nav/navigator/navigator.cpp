#include "nav/navigator/navigator.hpp"

#include <chrono>
#include <cmath>

namespace bipednav::nav {
namespace {

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The stage counter k runs when now >= start + k / f (absorbs float drift like RateGate).
bool Due(double now, double start, double frequency, long& count) {
  if (now + 1e-9 < start + static_cast<double>(count) / frequency) return false;
  ++count;
  while (now + 1e-9 >= start + static_cast<double>(count) / frequency) ++count;
  return true;
}

}  // namespace

Result<std::unique_ptr<Navigator>> Navigator::Create(const NavigatorConfig& given, const Eigen::Isometry3d& start,
                                                     double start_time) {
  NavigatorConfig c = given;
  if (!(c.base_height > 0.0 && c.base_height < 3.0)) return MakeError("nav.base_height must be in (0, 3) m");
  if (!(c.footprint_radius > 0.0 && c.footprint_radius < 2.0)) return MakeError("nav.footprint_radius must be in (0, 2) m");
  if (!(c.global_map_frequency > 0.0 && c.global_map_frequency <= 50.0)) return MakeError("nav.global_map_frequency must be in (0, 50] Hz");
  if (!(c.localization_fusion_gain > 0.0 && c.localization_fusion_gain <= 1.0)) return MakeError("nav.localization_fusion_gain must be in (0, 1]");
  if (!(c.goal_tolerance_fraction > 0.0 && c.goal_tolerance_fraction <= 1.0)) return MakeError("nav.goal_tolerance_fraction must be in (0, 1]");
  if (!(c.local_map_frequency > 0.0 && c.local_map_frequency <= 100.0)) return MakeError("nav.local_map_frequency must be in (0, 100] Hz");
  c.mapping.global_map.inflation.robot_radius = c.footprint_radius;
  c.mapping.local_map.inflation.robot_radius = c.footprint_radius;
  c.local_planner.footprint_radius = c.footprint_radius;
  c.odometry.initial_base_in_odom = start;
  auto maps = mapping::MapBuilder::Create(c.mapping);
  if (!maps) return MakeError("nav.mapping: " + maps.error());
  auto loam = odometry::LidarOdometry::Create(c.odometry);
  if (!loam) return MakeError("nav.odometry: " + loam.error());
  auto global = DStarGlobalPlanner::Create(c.global_planner, c.path_smoother);
  if (!global) return MakeError("nav." + global.error());
  auto local = TebLocalPlanner::Create(c.local_planner, c.local_obstacles);
  if (!local) return MakeError("nav." + local.error());
  auto free_space = std::make_shared<CostmapFreeSpace>(c.footprint_radius);
  auto exec = Executive::Create(c.executive, *global, *local, free_space);
  if (!exec) return MakeError("nav.executive: " + exec.error());
  return std::unique_ptr<Navigator>(new Navigator(c, std::move(*maps), std::move(*loam), *global, *local, free_space,
                                                  std::move(*exec), start, start_time));
}

Navigator::Navigator(const NavigatorConfig& c, mapping::MapBuilder maps, odometry::LidarOdometry loam,
                     std::shared_ptr<DStarGlobalPlanner> global, std::shared_ptr<TebLocalPlanner> local,
                     std::shared_ptr<CostmapFreeSpace> free_space, Executive exec, const Eigen::Isometry3d& start,
                     double t)
    : config_(c), maps_(std::move(maps)), loam_(std::move(loam)), global_(std::move(global)), local_(std::move(local)),
      free_space_(std::move(free_space)), executive_(std::move(exec)),
      tracker_(start, t, c.localization == odometry::LocalizationSource::kLoam ? c.localization_fusion_gain : 1.0),
      loam_gate_(c.loam_jump_gate_xy, c.loam_jump_gate_yaw),
      start_time_(t) {}

bool Navigator::SetGoal(const Pose2D& goal, double xy_tolerance, double yaw_tolerance) {
  // The goal may lie beyond the explored map: grow the map over it before the executive plans.
  if (std::isfinite(goal.x) && std::isfinite(goal.y)) maps_.EnsureGlobalMapCovers(goal.x, goal.y);
  force_global_update_ = true;
  return executive_.SetGoal(goal, xy_tolerance, yaw_tolerance);
}

void Navigator::AddLidarSweep(const LidarSweep& sweep) {
  if (config_.localization == odometry::LocalizationSource::kLoam) {
    const auto t0 = std::chrono::steady_clock::now();
    const odometry::OdometryEstimate est = loam_.Process(sweep);
    Time("odometry", MsSince(t0));
    if (est.degeneracy.degenerate) {
      ++degenerate_sweeps_;
      degeneracy_reason_ = est.degeneracy.reason;
    }
    // A walking robot's base height is known (it stands at base_height) and barely observable
    // for LOAM where floor and ceiling are out of view (it then drifts): pin it, keep x, y, yaw,
    // roll and pitch from the scan matching.
    if (std::optional<Eigen::Isometry3d> fix = loam_gate_.Check(est.base_in_odom, tracker_.base_in_odom())) {
      fix->translation().z() = config_.base_height;
      tracker_.SetFix(*fix, est.stamp);
    }
    tracker_.Predict(std::max(est.stamp, tracker_.stamp()), last_velocity_);
  }
  if (config_.mapping.use_lidar || config_.mapping.tracking_source == mapping::TrackingSource::kLidar) {
    const mapping::SensorFrameReport r = maps_.AddSensorFrames(std::vector<const DepthCloud*>{}, &sweep, tracker_.base_in_odom());
    Time("lidar_obstacles", r.lidar_ms);
  }
}

void Navigator::AddDepthFrames(const std::vector<DepthCloud>& frames) {
  if (frames.empty() || !config_.mapping.use_depth_cameras) return;
  tracker_.Predict(frames.front().stamp, last_velocity_);
  const mapping::SensorFrameReport r = maps_.AddSensorFrames(frames, nullptr, tracker_.base_in_odom());
  Time("filtering", r.filter_ms);
  Time("segmentation", r.segmentation_ms);
}

void Navigator::SetGroundTruth(const Eigen::Isometry3d& base_in_odom, double stamp) {
  if (config_.localization == odometry::LocalizationSource::kGroundTruth) tracker_.SetFix(base_in_odom, stamp);
}

ExecutiveOutput Navigator::Tick(double now, const Twist2D& velocity) {
  last_velocity_ = velocity;
  tracker_.Predict(now, velocity);
  const Pose2D pose = tracker_.pose2d();
  const bool global_due = Due(now, start_time_, config_.global_map_frequency, global_updates_);
  if (global_due || force_global_update_) {
    force_global_update_ = false;
    const auto t0 = std::chrono::steady_clock::now();
    const MapChange change = maps_.UpdateGlobalMap(pose);
    Time("global_costmap", MsSince(t0));
    global_->OnMapUpdate(maps_.global_map().grid(), change);
  }
  if (Due(now, start_time_, config_.local_map_frequency, local_updates_)) {
    const auto t0 = std::chrono::steady_clock::now();
    maps_.UpdateLocalMap(pose);
    Time("local_costmap", MsSince(t0));
  }
  local_->SetLocalCostmap(&maps_.local_map().grid());
  planning::ObstacleList moving;
  for (const perception::TrackedObstacle& t : maps_.moving_obstacles()) {
    planning::Obstacle o;
    o.position = t.position + t.velocity * std::max(0.0, now - t.stamp);
    o.velocity = t.velocity;
    o.radius = t.radius;
    moving.push_back(o);
  }
  local_->SetMovingObstacles(std::move(moving));
  free_space_->SetCostmap(&maps_.local_map().grid());
  const long local_calls = local_->calls();
  ExecutiveOutput out = executive_.Tick(now, pose, velocity);
  if (out.planner_ran) Time("global_planner", global_->last_plan_ms());
  if (local_->calls() != local_calls) Time("local_planner", local_->last_compute_ms());
  return out;
}

std::vector<StageTiming> Navigator::TakeTimings() {
  std::vector<StageTiming> out;
  out.swap(timings_);
  return out;
}

}  // namespace bipednav::nav
