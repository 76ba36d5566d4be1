#include "nav/navigator/navigator.hpp"

#include <cmath>
#include <sstream>

#include "nav/common/stage_timer.hpp"
#include "nav/navigator/navigator_parameters.hpp"

namespace bipednav::nav {
namespace {

// The stage counter k runs when now >= start + k / f (absorbs float drift like RateGate).
bool Due(double now, double start, double frequency, long& count) {
  if (now + 1e-9 < start + static_cast<double>(count) / frequency) return false;
  ++count;
  while (now + 1e-9 >= start + static_cast<double>(count) / frequency) ++count;
  return true;
}

// The values several modules hold a copy of must agree (NavigatorConfig::WithFootprintRadius
// sets the footprint's; the parameter table sets TEB's limits and the passing decision's together).
Result<void> CheckSharedValues(const NavigatorConfig& given) {
  NavigatorConfig c = given;  // (the fields are reached through mutable accessors)
  for (const SharedValue& shared : SharedValues()) {
    const double expected = shared.value(c);
    for (const auto& [name, field] : shared.copies) {
      if (field(c) == expected) continue;
      std::ostringstream out;
      out << name << " (" << field(c) << ") differs from nav." << shared.key << " (" << expected
          << "); set the copies together (NavigatorConfig::WithFootprintRadius, the parameter table)";
      return MakeError(out.str());
    }
  }
  return {};
}

}  // namespace

Result<std::unique_ptr<Navigator>> Navigator::Create(const NavigatorConfig& c, const Eigen::Isometry3d& start,
                                                     double start_time) {
  if (!(c.footprint_radius > 0.0 && c.footprint_radius < 2.0)) return MakeError("nav.footprint_radius must be in (0, 2) m");
  // The ranges a scenario file must meet hold for a config built in code too (one table).
  if (const auto valid = ValidateParameters(c); !valid) return MakeError(valid.error());
  if (const auto shared = CheckSharedValues(c); !shared) return MakeError(shared.error());
  auto maps = mapping::MapBuilder::Create(c.mapping);
  if (!maps) return MakeError("nav.mapping: " + maps.error());
  auto localizer = localization::Localizer::Create(c.localizer, start, start_time);
  if (!localizer) return MakeError("nav.localization: " + localizer.error());
  auto global = DStarGlobalPlanner::Create(c.global_planner, c.path_smoother);
  if (!global) return MakeError("nav." + global.error());
  auto local = TebLocalPlanner::Create(c.local_planner, c.local_obstacles, c.passing);
  if (!local) return MakeError("nav." + local.error());
  auto free_space = std::make_shared<CostmapFreeSpace>(c.footprint_radius);
  auto exec = Executive::Create(c.executive, *global, *local, free_space);
  if (!exec) return MakeError("nav.executive: " + exec.error());
  return std::unique_ptr<Navigator>(
      new Navigator(c, std::move(*maps), std::move(*localizer), *global, *local, std::move(*exec), start, start_time));
}

Navigator::Navigator(const NavigatorConfig& c, mapping::MapBuilder maps, localization::Localizer localizer,
                     std::shared_ptr<DStarGlobalPlanner> global, std::shared_ptr<TebLocalPlanner> local,
                     Executive exec, const Eigen::Isometry3d& start, double t)
    : config_(c), maps_(std::move(maps)), localizer_(std::move(localizer)), global_(std::move(global)),
      local_(std::move(local)), executive_(std::move(exec)), base_(start), start_time_(t) {}

bool Navigator::SetGoal(const Pose2D& goal, double xy_tolerance, double yaw_tolerance) {
  // The goal may lie beyond the explored map: grow the map over it before the executive plans.
  if (std::isfinite(goal.x) && std::isfinite(goal.y)) maps_.EnsureGlobalMapCovers(goal.x, goal.y);
  force_global_update_ = true;
  return executive_.SetGoal(goal, xy_tolerance, yaw_tolerance);
}

ExecutiveOutput Navigator::Step(const NavigatorInputs& in) {
  const double now = in.now;
  // Localisation: the fused estimate, or ground truth (the odometry-only track runs either way).
  const bool use_loam = config_.localization == odometry::LocalizationSource::kLoam;
  const LidarSweep* sweep_for_loam = use_loam ? in.lidar : nullptr;
  {
    const StageTimer timer(sweep_for_loam ? &timings_ : nullptr, "odometry");  // timed when LOAM ran
    const localization::SweepReport r = localizer_.Update(in.odometry, sweep_for_loam, maps_.moving_obstacles());
    if (sweep_for_loam) last_sweep_ = r;
  }
  base_ = use_loam || !in.true_base ? localizer_.Base() : *in.true_base;
  if (in.lidar && (config_.mapping.use_lidar || config_.mapping.tracking_source == mapping::TrackingSource::kLidar)) {
    maps_.AddSensorFrames(std::vector<const DepthCloud*>{}, in.lidar, base_, &timings_);
  }
  if (in.depth && !in.depth->empty() && config_.mapping.use_depth_cameras) {
    maps_.AddSensorFrames(*in.depth, nullptr, base_, &timings_);
  }

  const Pose2D pose = ToPose2D(base_);
  const Twist2D& velocity = in.odometry.velocity;
  const bool global_due = Due(now, start_time_, config_.global_map_frequency, global_updates_);
  if (global_due || force_global_update_) {
    force_global_update_ = false;
    MapChange change;
    {
      const StageTimer timer(&timings_, "global_costmap");
      change = maps_.UpdateGlobalMap(pose);
    }
    global_->OnMapUpdate(maps_.global_map().grid(), change);
  }
  if (Due(now, start_time_, config_.local_map_frequency, local_updates_)) {
    const StageTimer timer(&timings_, "local_costmap");
    maps_.UpdateLocalMap(pose);
  }
  PlanningInputs world;
  world.local_costmap = &maps_.local_map().grid();
  for (const perception::TrackedObstacle& t : maps_.moving_obstacles()) {
    world.movers.push_back(
        planning::Mover{t.id, t.position + t.velocity * std::max(0.0, now - t.stamp), t.velocity, t.radius, t.body_radius});
  }
  world.timings = &timings_;  // the planners time themselves ("global_planner", "local_planner")
  world.stamp = now;
  return executive_.Tick(now, pose, velocity, world);
}

StageTimings Navigator::TakeTimings() {
  StageTimings out;
  out.swap(timings_);
  return out;
}

}  // namespace bipednav::nav
