#include "nav/localization/localizer.hpp"

#include <algorithm>

#include "nav/common/planar_motion.hpp"
#include "nav/perception/moving_point_filter.hpp"

namespace bipednav::localization {
Result<void> Validate(const LocalizerConfig& config) {
  if (!(std::isfinite(config.mover_margin) && config.mover_margin >= 0.0))
    return MakeError("localizer: mover_margin must be finite and >= 0");
  return {};
}

Result<Localizer> Localizer::Create(const LocalizerConfig& config, const Eigen::Isometry3d& start_base, double start_time) {
  if (auto valid = Validate(config); !valid) return MakeError(valid.error());
  auto filter = PlanarPoseFilter::Create(config.filter, ToPose2D(start_base));
  if (!filter) return MakeError(filter.error());
  auto loam = odometry::LidarOdometry::Create(config.loam);
  if (!loam) return MakeError("loam: " + loam.error());
  return Localizer(config, std::move(*filter), std::move(*loam), start_base, start_time);
}

Localizer::Localizer(const LocalizerConfig& c, PlanarPoseFilter filter, odometry::LidarOdometry loam,
                     const Eigen::Isometry3d& start, double t)
    : config_(c), filter_(std::move(filter)), loam_(std::move(loam)), track_(start, t) {
  RollPitchOf(start.linear(), &last_reading_.roll, &last_reading_.pitch);
  last_reading_.height = start.translation().z();
  last_reading_.stamp = t;
}

Eigen::Isometry3d Localizer::Base() const {
  return ComposeBasePose(filter_.pose(), last_reading_.roll, last_reading_.pitch, last_reading_.height);
}

SweepReport Localizer::Update(const ProprioceptiveOdometry& reading, const LidarSweep* sweep,
                              const std::vector<perception::TrackedObstacle>& movers) {
  track_.Add(reading);
  const double start = reading.stamp - reading.dt;
  const double end = reading.stamp;
  // The reading's constant twist, applied up to the sweep's end first when it ends in between.
  const double split = sweep ? std::clamp(sweep->stamp + sweep->period, start, end) : end;
  if (reading.dt > 0.0) filter_.Predict(reading.velocity, split - start);
  last_reading_ = reading;
  SweepReport report;
  if (sweep) report = Fuse(*sweep, movers);
  if (reading.dt > 0.0) filter_.Predict(reading.velocity, end - split);
  return report;
}

SweepReport Localizer::Fuse(const LidarSweep& sweep, const std::vector<perception::TrackedObstacle>& movers) {
  SweepReport report;
  ++sweeps_;
  const double end = sweep.stamp + sweep.period;
  odometry::MotionPrior prior;
  prior.base_in_odom = Base();
  prior.base_motion = track_.BaseAt(sweep.stamp).inverse() * track_.BaseAt(end);
  prior.ground_z = prior.base_in_odom.translation().z() - last_reading_.height;
  const LidarSweep kept =
      perception::WithoutMovingPoints(sweep, movers, prior.base_in_odom * sweep.sensor_to_base, config_.mover_margin);
  report.removed_points = static_cast<int>(sweep.points.size() - kept.points.size());

  const odometry::ScanMatch match = loam_.Match(kept, prior);
  report.registered = match.registered;
  report.degenerate = match.localizability.degenerate;
  report.weak_directions = match.registered ? match.weak_directions : match.localizability.reason;
  if (report.degenerate) ++degenerate_sweeps_;
  if (match.registered) {
    report.outcome = filter_.Update(ToPose2D(match.base_in_odom), match.planar_information);
    if (report.outcome == FixOutcome::kRejected) {
      ++rejected_fixes_;
      return report;  // a rejected fix never enters the map
    }
    loam_.Insert(match.base_in_odom);
    return report;
  }
  loam_.Insert(prior.base_in_odom);  // no map yet, or too few features: the prior places the sweep
  return report;
}

}  // namespace bipednav::localization
