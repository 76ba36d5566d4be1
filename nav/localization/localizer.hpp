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
//
// Deferred fixes (`deferred_fixes`, the default): a sweep's match runs while the next sweep is
// simulated (on a background thread when LOAM has more than one thread), and its fix is fused
// when the next sweep completes, one sweep period (0.1 s) after the sweep's end, as a LiDAR
// odometry running beside the robot delivers it. The fix still acts at its own time: the filter
// goes back to its state at the sweep's end, fuses the fix there and replays the odometry
// predictions since (the filter is linearised per step, so the replay equals fusing on time and
// predicting afterwards). Meanwhile the pose is proprioception's from the last fused fix on. The
// result is the same with or without the thread (the match reads only what it was given at its
// start; nothing reads its output before the next sweep).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nav/common/background_task.hpp"
#include "nav/localization/odometry_track.hpp"
#include "nav/localization/planar_pose_filter.hpp"
#include "nav/odometry/lidar_odometry.hpp"
#include "nav/perception/moving_obstacle_tracker.hpp"

namespace bipednav::localization {

struct LocalizerConfig {
  PlanarPoseFilterConfig filter;
  odometry::LidarOdometryConfig loam;
  double mover_margin = 0.25;  // m around a tracked mover whose returns LOAM does not see
  bool deferred_fixes = true;  // fuse a sweep's fix when the next sweep completes (header comment)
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
  ~Localizer();  // waits for a match in flight
  Localizer(Localizer&&) noexcept;

  /// One control cycle: its odometry reading and the sweep completed in it (or null), with the
  /// tracked moving obstacles (odometry frame). Returns the report of the sweep fused in this
  /// cycle (default without one): this sweep's, or with deferred fixes the previous sweep's.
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
  // LOAM and the sweep it is matching: what the match task reads and writes (on the heap, so a
  // moved Localizer's task keeps its address).
  struct Matching {
    odometry::LidarOdometry loam;
    std::optional<Eigen::Isometry3d> insert;  // where the previous sweep enters the map (first)
    LidarSweep sweep;                         // without the movers' returns
    odometry::MotionPrior prior;
    odometry::ScanMatch match;                // the task's output
    explicit Matching(odometry::LidarOdometry l) : loam(std::move(l)) {}
  };
  // The sweep in flight: the filter at its end (before any fix) and the predictions applied since.
  struct InFlight {
    PlanarPoseFilter filter_at_end;
    std::vector<std::pair<Twist2D, double>> replay;  // (velocity, dt)
    int removed_points = 0;
  };

  Localizer(const LocalizerConfig& c, PlanarPoseFilter filter, odometry::LidarOdometry loam, const Eigen::Isometry3d& start,
            double t);
  void Predict(const Twist2D& velocity, double dt);
  /// Removes the movers' returns and starts matching the sweep from the filter's pose now.
  void StartMatch(const LidarSweep& sweep, const std::vector<perception::TrackedObstacle>& movers);
  /// Waits for the sweep in flight, fuses its fix at its time and decides where it enters the map.
  SweepReport FuseInFlight();

  LocalizerConfig config_;
  PlanarPoseFilter filter_;
  std::unique_ptr<Matching> matching_;
  std::unique_ptr<BackgroundTask> task_;
  std::optional<InFlight> in_flight_;
  OdometryTrack track_;
  ProprioceptiveOdometry last_reading_;  // attitude and height of the base
  int sweeps_ = 0, degenerate_sweeps_ = 0, rejected_fixes_ = 0;
};

}  // namespace bipednav::localization
