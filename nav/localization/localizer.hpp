// The localiser: proprioceptive odometry fused with degeneracy-aware LOAM (issue 13).
//   every control cycle: the odometry reading advances the planar pose filter (prediction) and
//       the odometry-only track;
//   a completed LiDAR sweep: returns of tracked moving obstacles are removed
//       (perception/moving_point_filter.hpp); LOAM matches it (odometry/lidar_odometry.hpp),
//       seeded with the filter's pose at the sweep's end and de-skewed with the odometry's
//       motion over the sweep; the fix is fused in the directions the scene constrains
//       (planar_pose_filter.hpp: weak directions follow proprioception, outliers are rejected);
//       the sweep enters LOAM's map at the fused pose unless its fix was rejected.
// A sweep that ends inside the cycle splits the cycle's reading at the sweep's end, so the fix
// is fused at its own time. The 6-DoF base pose is the filter's planar pose with the odometry's
// attitude and height. Frames: odometry frame (anchored at the start pose); m, rad, s.
#pragma once

#include <string>
#include <vector>

#include "nav/localization/odometry_track.hpp"
#include "nav/localization/planar_pose_filter.hpp"
#include "nav/odometry/lidar_odometry.hpp"
#include "nav/perception/moving_obstacle_tracker.hpp"

namespace bipednav::localization {

struct LocalizerConfig {
  PlanarPoseFilterConfig filter;
  odometry::LidarOdometryConfig loam;
  double mover_margin = 0.25;  // m around a tracked mover whose returns LOAM does not see
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const LocalizerConfig& config);

/// What happened to one LiDAR sweep.
struct SweepReport {
  bool registered = false;   // LOAM matched it against its map
  bool degenerate = false;   // some planar direction was weakly constrained (or too few features)
  FixOutcome outcome = FixOutcome::kNoInformation;
  std::string weak_directions;  // e.g. "x, y, yaw", "along 90 deg"; "" when none
  int removed_points = 0;       // returns on tracked movers
};

class Localizer {
 public:
  static Result<Localizer> Create(const LocalizerConfig& config, const Eigen::Isometry3d& start_base, double start_time);

  /// One control cycle: its odometry reading and the sweep completed in it (or null), with the
  /// tracked moving obstacles (odometry frame). Returns the sweep's report (default without one).
  SweepReport Update(const ProprioceptiveOdometry& reading, const LidarSweep* sweep,
                     const std::vector<perception::TrackedObstacle>& movers);

  /// The fused 6-DoF base pose now.
  Eigen::Isometry3d Base() const;
  Pose2D Pose() const { return filter_.pose(); }
  /// Proprioception alone, dead-reckoned from the start.
  Pose2D OdometryOnlyPose() const { return track_.Pose(); }
  const PlanarPoseFilter& filter() const { return filter_; }

  int sweeps() const { return sweeps_; }
  int degenerate_sweeps() const { return degenerate_sweeps_; }
  int rejected_fixes() const { return rejected_fixes_; }

 private:
  Localizer(const LocalizerConfig& c, PlanarPoseFilter filter, odometry::LidarOdometry loam, const Eigen::Isometry3d& start,
            double t);
  SweepReport Fuse(const LidarSweep& sweep, const std::vector<perception::TrackedObstacle>& movers);

  LocalizerConfig config_;
  PlanarPoseFilter filter_;
  odometry::LidarOdometry loam_;
  OdometryTrack track_;
  ProprioceptiveOdometry last_reading_;  // attitude and height of the base
  int sweeps_ = 0, degenerate_sweeps_ = 0, rejected_fixes_ = 0;
};

}  // namespace bipednav::localization
