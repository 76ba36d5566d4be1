#include "nav/mapping/map_builder.hpp"

namespace bipednav::mapping {

namespace {
// Stamp of the first frame (the frames of one call share their pose and time).
double FirstStamp(const std::vector<const DepthCloud*>& depth) {
  for (const DepthCloud* d : depth) {
    if (d != nullptr) return d->stamp;
  }
  return 0.0;
}

// The observation without the obstacle points within (radius + margin) of a mover, each
// predicted to `stamp` with its velocity.
Observation WithoutMovers(const Observation& obs, const std::vector<perception::TrackedObstacle>& movers,
                          double stamp, double margin) {
  Observation out;
  out.origin = obs.origin;
  out.free_points = obs.free_points;
  out.obstacles.reserve(obs.obstacles.size());
  for (const Eigen::Vector3f& p : obs.obstacles) {
    bool on_mover = false;
    for (const perception::TrackedObstacle& m : movers) {
      const Eigen::Vector2d at = m.position + m.velocity * (stamp - m.stamp);
      const double r = m.radius + margin;
      on_mover |= (Eigen::Vector2d(p.x(), p.y()) - at).squaredNorm() <= r * r;
    }
    if (!on_mover) out.obstacles.push_back(p);
  }
  return out;
}
}  // namespace

MapBuilderConfig WithGroundHeight(MapBuilderConfig c, double ground_z) {
  c.depth_filter.ground_min_z += ground_z;
  c.depth_filter.max_obstacle_height += ground_z;
  c.ground_segmentation.ground_z += ground_z;
  c.lidar.ground_z += ground_z;
  c.lidar.max_obstacle_height += ground_z;
  return c;
}

Result<MapBuilder> MapBuilder::Create(const MapBuilderConfig& c) {
  auto filter = perception::CloudFilter::Create(c.depth_filter);
  if (!filter) return MakeError(filter.error());
  auto segmenter = perception::RansacGroundSegmenter::Create(c.ground_segmentation);
  if (!segmenter) return MakeError(segmenter.error());
  auto lidar = perception::LidarObstacleExtractor::Create(c.lidar);
  if (!lidar) return MakeError(lidar.error());
  auto tracker = perception::MovingObstacleTracker::Create(c.tracking);
  if (!tracker) return MakeError(tracker.error());
  auto global = GlobalMap::Create(c.global_map);
  if (!global) return MakeError(global.error());
  auto local = LocalMap::Create(c.local_map);
  if (!local) return MakeError(local.error());
  return MapBuilder(c, std::move(filter.value()), std::move(segmenter.value()), std::move(lidar.value()),
                    std::move(tracker.value()), std::move(global.value()), std::move(local.value()));
}

void MapBuilder::AddObservation(const Observation& observation) {
  global_.AddObservation(observation);
  local_.AddObservation(observation);
}

SensorFrameReport MapBuilder::AddSensorFrames(const std::vector<const DepthCloud*>& depth, const LidarSweep* lidar,
                                              const Eigen::Isometry3d& base_in_odom, StageTimings* timings) {
  SensorFrameReport report;
  if (config_.use_depth_cameras && !depth.empty()) {
    perception::FilteredCloud cloud;
    {
      const StageTimer timer(timings, "filtering");
      cloud = filter_.Filter(depth, base_in_odom);
    }
    report.filter = cloud.stats;
    perception::GroundSegmentation seg;
    {
      const StageTimer timer(timings, "segmentation");
      seg = segmenter_.Segment(cloud.points);
    }
    report.ground_points = seg.ground.size();
    report.obstacle_points = seg.obstacles.size();
    report.below_ground_points = seg.below_ground;
    report.ground_plane_found = seg.plane_found;
    if (cloud.stats.points_in > 0) {
      reduction_sum_ += cloud.stats.Reduction();
      ++frames_;
    }
    const double stamp = FirstStamp(depth);
    if (config_.tracking_source == TrackingSource::kDepth) {
      tracker_.Update(seg.obstacles, stamp, Eigen::Vector2d(cloud.origin.x(), cloud.origin.y()));
    }
    Observation& obs = last_depth_;
    obs.origin = cloud.origin;
    obs.obstacles = std::move(seg.obstacles);
    obs.free_points = std::move(seg.ground);
    const std::vector<perception::TrackedObstacle> movers =
        config_.global_map_mover_margin >= 0.0 ? tracker_.Moving() : std::vector<perception::TrackedObstacle>{};
    if (movers.empty()) {
      AddObservation(obs);
    } else {
      Observation static_part = WithoutMovers(obs, movers, stamp, config_.global_map_mover_margin);
      report.points_on_movers = obs.obstacles.size() - static_part.obstacles.size();
      global_.AddObservation(static_part);
      local_.AddObservation(obs);
    }
  }
  const bool track_lidar = config_.tracking_source == TrackingSource::kLidar;
  if ((config_.use_lidar || track_lidar) && lidar != nullptr) {
    perception::LidarObstacles lo;
    {
      const StageTimer timer(timings, "lidar_obstacles");
      lo = lidar_.Extract(*lidar, base_in_odom);
    }
    report.lidar_obstacle_points = lo.obstacles.size();
    if (track_lidar) {
      tracker_.Update(lo.obstacles, lidar->stamp + 0.5 * lidar->period, Eigen::Vector2d(lo.origin.x(), lo.origin.y()));
    }
    if (!config_.use_lidar) return report;
    Observation obs;
    obs.origin = lo.origin;
    obs.obstacles = std::move(lo.obstacles);
    obs.free_points = std::move(lo.ground);
    AddObservation(obs);
  }
  return report;
}

SensorFrameReport MapBuilder::AddSensorFrames(const std::vector<DepthCloud>& depth, const LidarSweep* lidar,
                                              const Eigen::Isometry3d& base_in_odom, StageTimings* timings) {
  std::vector<const DepthCloud*> ptrs;
  ptrs.reserve(depth.size());
  for (const DepthCloud& d : depth) ptrs.push_back(&d);
  return AddSensorFrames(ptrs, lidar, base_in_odom, timings);
}

}  // namespace bipednav::mapping
