#include "nav/localization/localizer.hpp"

#include <algorithm>

#include "nav/common/parallel_for.hpp"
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
    : config_(c),
      filter_(std::move(filter)),
      matching_(std::make_unique<Matching>(std::move(loam))),
      // A thread only pays when the match overlaps the next sweep's simulation on another core.
      task_(std::make_unique<BackgroundTask>(c.deferred_fixes && ParallelFor::ThreadCount(c.loam.threads) > 1)),
      track_(start, t) {
  RollPitchOf(start.linear(), &last_reading_.roll, &last_reading_.pitch);
  last_reading_.height = start.translation().z();
  last_reading_.stamp = t;
}

Localizer::~Localizer() = default;
Localizer::Localizer(Localizer&&) noexcept = default;

Eigen::Isometry3d Localizer::Base() const {
  return ComposeBasePose(filter_.pose(), last_reading_.roll, last_reading_.pitch, last_reading_.height);
}

void Localizer::Predict(const Twist2D& velocity, double dt) {
  filter_.Predict(velocity, dt);
  if (in_flight_) in_flight_->replay.emplace_back(velocity, dt);
}

SweepReport Localizer::Update(const ProprioceptiveOdometry& reading, const LidarSweep* sweep,
                              const std::vector<perception::TrackedObstacle>& movers) {
  track_.Add(reading);
  const double start = reading.stamp - reading.dt;
  const double end = reading.stamp;
  // The reading's constant twist, applied up to the sweep's end first when it ends in between.
  const double split = sweep ? std::clamp(sweep->stamp + sweep->period, start, end) : end;
  if (reading.dt > 0.0) Predict(reading.velocity, split - start);
  last_reading_ = reading;
  SweepReport report;
  if (sweep && config_.deferred_fixes) {
    report = FuseInFlight();  // the previous sweep's (none for the first)
    StartMatch(*sweep, movers);
  } else if (sweep) {
    StartMatch(*sweep, movers);
    report = FuseInFlight();
  }
  if (reading.dt > 0.0) Predict(reading.velocity, end - split);
  return report;
}

void Localizer::StartMatch(const LidarSweep& sweep, const std::vector<perception::TrackedObstacle>& movers) {
  Matching& m = *matching_;
  const double end = sweep.stamp + sweep.period;
  m.prior = odometry::MotionPrior{};
  m.prior.base_in_odom = Base();
  m.prior.base_motion = track_.BaseAt(sweep.stamp).inverse() * track_.BaseAt(end);
  m.prior.ground_z = m.prior.base_in_odom.translation().z() - last_reading_.height;
  m.sweep = perception::WithoutMovingPoints(sweep, movers, m.prior.base_in_odom * sweep.sensor_to_base, config_.mover_margin);
  in_flight_ = InFlight{filter_, {}, static_cast<int>(sweep.points.size() - m.sweep.points.size())};
  task_->Start([&m] {
    if (m.insert) m.loam.Insert(*m.insert);  // the previous sweep, before this one is matched
    m.insert.reset();
    m.match = m.loam.Match(m.sweep, m.prior);
  });
}

SweepReport Localizer::FuseInFlight() {
  SweepReport report;
  if (!in_flight_) return report;
  task_->Wait();
  Matching& m = *matching_;
  InFlight flight = std::move(*in_flight_);
  in_flight_.reset();
  ++sweeps_;
  const odometry::ScanMatch& match = m.match;
  report.removed_points = flight.removed_points;
  report.registered = match.registered;
  report.degenerate = match.localizability.degenerate;
  report.weak_directions = match.registered ? match.weak_directions : match.localizability.reason;
  if (report.degenerate) ++degenerate_sweeps_;
  if (!match.registered) {
    m.insert = m.prior.base_in_odom;  // no map yet, or too few features: the prior places the sweep
    return report;
  }
  // The fix at the sweep's end, then the odometry since (none when fused at once).
  PlanarPoseFilter& f = flight.filter_at_end;
  report.outcome = f.Update(ToPose2D(match.base_in_odom), match.planar_information);
  for (const auto& [velocity, dt] : flight.replay) f.Predict(velocity, dt);
  filter_ = std::move(f);
  if (report.outcome == FixOutcome::kRejected) {
    ++rejected_fixes_;  // a rejected fix never enters the map
    return report;
  }
  m.insert = match.base_in_odom;
  return report;
}

}  // namespace bipednav::localization
