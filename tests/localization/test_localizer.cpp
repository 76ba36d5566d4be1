// The localiser's deferred fixes (localizer.hpp): a sweep's fix fused one sweep late, by going
// back to the filter's state at the sweep's end and replaying the odometry since, must equal the
// fix fused on time (the immediate mode, which is the sequence of the filter's own equations) -
// bit for bit, since the same operations run in the same order. The match on a background thread
// must give exactly what it gives on the caller, and the reports must say which sweep they are.
// Sweeps come from the analytic ray-cast room of the odometry tests (Digit's VLP-16 mounting, a
// walking base); the odometry overstates the walked distance by 5 % so that fixes move the pose.
#include <gtest/gtest.h>

#include <vector>

#include "nav/common/planar_motion.hpp"
#include "nav/common/planar_projection.hpp"
#include "nav/localization/localizer.hpp"
#include "tests/odometry/scene_raycaster.hpp"

namespace bipednav::localization {
namespace {

namespace ot = odometry::testing;

constexpr double kStep = 0.005;     // s, control cycle
constexpr double kPeriod = 0.1;     // s, LiDAR sweep
constexpr int kStepsPerSweep = 20;  // kPeriod / kStep

struct Walk {
  ot::Trajectory base;
  Eigen::Isometry3d sensor_to_base = ot::DigitSensorToBase();
  ot::Scene scene = ot::Scene::FurnishedRoom();

  Walk() {
    ot::WalkOptions w;
    w.start = Eigen::Vector3d(-1.0, -0.5, 0.0);
    w.yaw_rate = {{1.0, 0.0}, {3.0, 0.3}};
    base = ot::WalkingBaseTrajectory(w);
  }
  // The reading of the cycle ending at t: the true planar twist, 5 % too fast.
  ProprioceptiveOdometry Reading(double t) const {
    ProprioceptiveOdometry r;
    r.stamp = t;
    r.dt = kStep;
    r.velocity = PlanarTwistBetween(ToPose2D(base(t - kStep)), ToPose2D(base(t)), kStep);
    r.velocity.vx *= 1.05;
    r.velocity.vy *= 1.05;
    const Eigen::Isometry3d b = base(t);
    RollPitchOf(b.linear(), &r.roll, &r.pitch);
    r.height = b.translation().z();
    return r;
  }
  LidarSweep Sweep(int k, bool empty = false) const {
    LidarSweep s;
    if (!empty) {
      ot::SweepOptions o;
      o.columns = 900;
      o.range_noise_sigma = 0.01;
      o.seed = static_cast<std::uint64_t>(k);
      s = ot::CastSweep(scene, ot::SensorTrajectory(base, sensor_to_base), kPeriod * k, o);
    }
    s.stamp = kPeriod * k;
    s.period = kPeriod;
    s.sensor_to_base = sensor_to_base;
    return s;
  }
};

LocalizerConfig Config(bool deferred, int loam_threads) {
  LocalizerConfig c;
  c.deferred_fixes = deferred;
  c.loam.threads = loam_threads;
  c.loam.map.min_age = 0.0;  // match the previous sweep's points at once (a short walk)
  return c;
}

struct Trace {
  std::vector<Vector4d> state;  // after every cycle
  std::vector<Matrix4d> covariance;
  std::vector<SweepReport> reports;  // one per sweep handed over
  int sweeps = 0;
};

// Runs `cycles` control cycles; cycle i ends at (i + 1) kStep, and the sweeps end with every
// kStepsPerSweep-th cycle. Sweeps listed in `empty` have no returns.
Trace RunWalk(const Walk& walk, const std::vector<LidarSweep>& sweeps, const LocalizerConfig& config, int cycles) {
  auto loc = Localizer::Create(config, walk.base(0.0), 0.0);
  EXPECT_TRUE(static_cast<bool>(loc)) << loc.error();
  Trace out;
  for (int i = 0; i < cycles; ++i) {
    const double t = kStep * (i + 1);
    const LidarSweep* sweep = nullptr;
    if ((i + 1) % kStepsPerSweep == 0 && (i + 1) / kStepsPerSweep - 1 < static_cast<int>(sweeps.size()))
      sweep = &sweeps[static_cast<std::size_t>((i + 1) / kStepsPerSweep - 1)];
    const SweepReport r = loc->Update(walk.Reading(t), sweep, {});
    if (sweep) out.reports.push_back(r);
    out.state.push_back(loc->filter().state());
    out.covariance.push_back(loc->filter().covariance());
  }
  out.sweeps = loc->sweeps();
  return out;
}

TEST(Localizer, DeferredFixEqualsTheFixFusedAtItsOwnTime) {
  // Sweep 0 starts the map, sweep 1 is matched against it, sweep 2 has no returns (no fix): the
  // only fix is sweep 1's. Immediate mode fuses it at 0.2 s; deferred mode at 0.3 s, going back.
  const Walk walk;
  const std::vector<LidarSweep> sweeps = {walk.Sweep(0), walk.Sweep(1), walk.Sweep(2, /*empty=*/true)};
  const int cycles = 3 * kStepsPerSweep + 5;
  const Trace now = RunWalk(walk, sweeps, Config(false, 1), cycles);
  const Trace late = RunWalk(walk, sweeps, Config(true, 1), cycles);
  ASSERT_EQ(now.reports.size(), 3u);
  ASSERT_EQ(late.reports.size(), 3u);
  EXPECT_TRUE(now.reports[1].registered);
  EXPECT_EQ(now.reports[1].outcome, FixOutcome::kAccepted);
  // The fix moved the estimate (else this test would show nothing).
  const int fused_now = 2 * kStepsPerSweep - 1;  // the cycle ending at 0.2 s
  EXPECT_GT((now.state[fused_now].head<2>() - late.state[fused_now].head<2>()).norm(), 1e-3);
  // Up to that cycle both are the same prediction; from 0.3 s on they are the same fused state.
  for (int i = 0; i < cycles; ++i) {
    if (i >= fused_now && i < 3 * kStepsPerSweep - 1) continue;  // the fix is still in flight
    EXPECT_EQ(now.state[i], late.state[i]) << "cycle " << i;
    EXPECT_EQ(now.covariance[i], late.covariance[i]) << "cycle " << i;
  }
  // The reports say which sweep they are: deferred mode's come one sweep late.
  EXPECT_FALSE(late.reports[0].registered);  // nothing fused yet
  EXPECT_EQ(late.reports[0].outcome, FixOutcome::kNoInformation);
  EXPECT_FALSE(late.reports[1].registered);  // sweep 0's: no map yet
  EXPECT_FALSE(now.reports[0].registered);
  EXPECT_TRUE(late.reports[2].registered);  // sweep 1's
  EXPECT_EQ(late.reports[2].outcome, now.reports[1].outcome);
  EXPECT_EQ(late.reports[2].weak_directions, now.reports[1].weak_directions);
  EXPECT_EQ(now.sweeps, 3);
  EXPECT_EQ(late.sweeps, 2);  // sweep 2 is still in flight
}

TEST(Localizer, BackgroundMatchGivesExactlyTheCallersResult) {
  // Two seconds of walking and turning, every sweep matched: LOAM on a background thread with a
  // two-thread pool against LOAM on the caller with none.
  const Walk walk;
  std::vector<LidarSweep> sweeps;
  for (int k = 0; k < 20; ++k) sweeps.push_back(walk.Sweep(k));
  const int cycles = 20 * kStepsPerSweep + 3;
  const Trace inline_run = RunWalk(walk, sweeps, Config(true, 1), cycles);
  const Trace threaded = RunWalk(walk, sweeps, Config(true, 2), cycles);
  ASSERT_EQ(inline_run.state.size(), threaded.state.size());
  for (std::size_t i = 0; i < inline_run.state.size(); ++i) {
    ASSERT_EQ(inline_run.state[i], threaded.state[i]) << "cycle " << i;
    ASSERT_EQ(inline_run.covariance[i], threaded.covariance[i]) << "cycle " << i;
  }
  int accepted = 0;
  for (const SweepReport& r : threaded.reports) accepted += r.outcome == FixOutcome::kAccepted ? 1 : 0;
  EXPECT_GE(accepted, 15);  // the walk was matched, not skipped
  EXPECT_EQ(threaded.sweeps, 19);
}

TEST(Localizer, DeferredFixesKeepTheWalkOnTrack) {
  // With the odometry 5 % long, deferred fixes keep the estimate as close to the truth as fixes
  // fused at once do (within 2 cm), and far closer than proprioception alone.
  const Walk walk;
  std::vector<LidarSweep> sweeps;
  for (int k = 0; k < 30; ++k) sweeps.push_back(walk.Sweep(k));
  const int cycles = 30 * kStepsPerSweep;
  const Trace now = RunWalk(walk, sweeps, Config(false, 1), cycles);
  const Trace late = RunWalk(walk, sweeps, Config(true, 1), cycles);
  const Eigen::Vector2d truth = walk.base(kStep * cycles).translation().head<2>();
  const double err_now = (now.state.back().head<2>() - truth).norm();
  const double err_late = (late.state.back().head<2>() - truth).norm();
  auto loc = Localizer::Create(Config(true, 1), walk.base(0.0), 0.0);
  for (int i = 0; i < cycles; ++i) loc->Update(walk.Reading(kStep * (i + 1)), nullptr, {});
  const double err_odometry = (Eigen::Vector2d(loc->Pose().x, loc->Pose().y) - truth).norm();
  EXPECT_LT(err_now, 0.03);
  EXPECT_LT(err_late, err_now + 0.02);
  EXPECT_GT(err_odometry, 3.0 * err_late);
}

}  // namespace
}  // namespace bipednav::localization
