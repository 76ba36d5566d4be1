#include "sim/run/scenario_runner.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <thread>

#include "nav/common/parallel_for.hpp"
#include "sim/world/mujoco_messages.hpp"

namespace bipednav::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Running localisation error against ground truth (planar base position).
struct LocalizationError {
  double sum_sq = 0.0;
  long samples = 0;
  void Add(const Pose2D& estimate, const Pose2D& truth) {
    const double e = Distance(estimate, truth);
    sum_sq += e * e;
    ++samples;
  }
  double Rmse() const { return samples ? std::sqrt(sum_sq / static_cast<double>(samples)) : 0.0; }
};

// One sim step's output waiting for the navigator, with the ground truth and sim time of then.
struct PendingStep {
  SensorOutput out;
  Eigen::Isometry3d truth;
  double now;
  PendingStep(SensorOutput o, const Eigen::Isometry3d& t, double n) : out(std::move(o)), truth(t), now(n) {}
  // Ground truth reaches the navigator only as the ground_truth localisation source; the
  // metrics compare the estimate against it.
  nav::NavigatorInputs Inputs(odometry::LocalizationSource source) const {
    nav::NavigatorInputs in;
    in.now = now;
    in.odometry = out.odometry;
    in.lidar = out.lidar ? &*out.lidar : nullptr;
    in.depth = &out.depth;
    if (source == odometry::LocalizationSource::kGroundTruth) in.true_base = &truth;
    return in;
  }
};

}  // namespace

Result<std::unique_ptr<ScenarioRunner>> ScenarioRunner::Create(const Scenario& scenario, const RunOptions& options,
                                                               std::unique_ptr<WalkingController> controller) {
  std::unique_ptr<ScenarioRunner> r(new ScenarioRunner());
  r->scenario_ = scenario;
  if (options.seed) r->scenario_.seed = *options.seed;
  r->options_ = options;
  const double start_time = controller ? controller->State().stamp : 0.0;
  auto sim = Simulation::Create(r->scenario_, options.simulation, std::move(controller));
  if (!sim) return MakeError(sim.error());
  r->sim_ = std::move(*sim);
  // The odometry frame is anchored at the robot's known start pose, so it coincides with the world.
  // One thread count for the run: the sensor simulation's pool, LOAM's and TEB's (any count, same
  // result).
  nav::NavigatorConfig nav_config = options.nav;
  nav_config.localizer.loam.threads = options.simulation.sensors.ray_threads;
  nav_config.local_planner.threads = options.simulation.sensors.ray_threads;
  auto nav = nav::Navigator::Create(nav_config, r->sim_->ControllerState().base_in_world, start_time);
  if (!nav) return MakeError(nav.error());
  r->navigator_ = std::move(*nav);
  return r;
}

RunMetrics ScenarioRunner::Run(const StepObserver& observer) {
  RunMetrics m;
  m.scenario = scenario_.name;
  m.seed = scenario_.seed;
  m.localization.source = odometry::ToString(options_.nav.localization);
  TimingStats timing;
  LocalizationError loc;
  const auto wall_start = Clock::now();
  const double t_start = sim_->time();
  int goal_index = -1;
  bool goal_done = false;  // the current goal was reached
  Twist2D command;
  // The sensor output of the last sim step with its ground truth, for the navigator.
  std::optional<PendingStep> pending;
  ParallelFor pool(options_.pipelined ? options_.simulation.sensors.ray_threads : 1);
  bool finished = false;
  auto finish = [&](RunOutcome outcome, std::string detail) {
    m.outcome = outcome;
    m.outcome_detail = std::move(detail);
    finished = true;
  };
  try {
    while (!finished) {
      const double t = sim_->time();
      // Hand over every goal whose time has come (each replaces the previous).
      while (goal_index + 1 < static_cast<int>(scenario_.goals.size()) && scenario_.goals[goal_index + 1].time <= t + 1e-9) {
        ++goal_index;
        goal_done = false;
        const Goal& g = scenario_.goals[goal_index];
        // The navigator aims tighter than the judge, so localisation error does not fail the run.
        const double f = options_.nav.goal_tolerance_fraction;
        navigator_->SetGoal(g.pose, f * scenario_.success.xy_tolerance, f * scenario_.success.yaw_tolerance);
      }
      if (options_.stop != nullptr && options_.stop->load()) {
        finish(RunOutcome::kFailed, "stopped on request");
        break;
      }
      if (t - t_start >= scenario_.duration - 1e-9) {
        finish(RunOutcome::kTimeout, "the last goal was not reached within " + std::to_string(scenario_.duration) + " s");
        break;
      }
      // The sim step (with `command`) and the navigator's step on the sensor output of the step
      // before it: one after the other, or side by side on the pool when pipelined.
      const bool navigate = !options_.pipelined || pending.has_value();
      SensorOutput next;
      StageTimings sensor_ms;
      std::exception_ptr sim_error, nav_error;
      nav::ExecutiveOutput exec;
      auto sim_step = [&] {
        try {
          const StageTimer timer(&sensor_ms, "sensor_simulation");
          next = sim_->Step(command);
        } catch (...) {
          sim_error = std::current_exception();
        }
      };
      auto nav_step = [&] {
        try {
          exec = navigator_->Step(pending->Inputs(options_.nav.localization));
        } catch (...) {
          nav_error = std::current_exception();
        }
      };
      if (!options_.pipelined) {
        sim_step();
        if (sim_error) std::rethrow_exception(sim_error);
        pending.emplace(std::move(next), sim_->ControllerState().base_in_world, sim_->time());
      } else if (navigate) {
        pool.RunTasks({nav_step, sim_step});  // the navigator (usually the longer) first
      } else {
        sim_step();  // the first step: nothing to navigate on yet
      }
      if (sim_error) std::rethrow_exception(sim_error);
      if (nav_error) std::rethrow_exception(nav_error);
      timing.Add(sensor_ms);
      if (!sim_->controller_status().ok) {
        finish(RunOutcome::kFailed, "walking controller: " + sim_->controller_status().message);
        break;
      }
      if (!sim_->warnings().empty()) {
        finish(RunOutcome::kFailed, "MuJoCo warning: " + sim_->warnings().front());
        break;
      }
      if (!navigate) {
        pending.emplace(std::move(next), sim_->ControllerState().base_in_world, sim_->time());
        continue;
      }
      if (!options_.pipelined) nav_step();
      if (nav_error) std::rethrow_exception(nav_error);
      const SensorOutput& out = pending->out;
      const Eigen::Isometry3d& truth = pending->truth;
      if (out.lidar) loc.Add(navigator_->EstimatedPose(), ToPose2D(truth));
      const StageTimings stage_ms = navigator_->TakeTimings();
      timing.Add(stage_ms);
      command = exec.command;
      if (observer) observer(StepView{*sim_, *navigator_, exec, goal_index, out, stage_ms});

      if (sim_->safety().collisions() > 0) {
        finish(RunOutcome::kCollision, "the robot touched an obstacle or a wall");
        break;
      }
      if (goal_index >= 0 && !goal_done && exec.state == nav::ExecutiveState::kSucceeded) {
        const Goal& g = scenario_.goals[goal_index];
        const Pose2D p = sim_->controller().PlanarPose();
        const double exy = Distance(p, g.pose), eyaw = std::abs(AngleDiff(p.yaw, g.pose.yaw));
        if (exy <= scenario_.success.xy_tolerance && eyaw <= scenario_.success.yaw_tolerance) {
          goal_done = true;
          ++m.goals_reached;
          if (goal_index + 1 == static_cast<int>(scenario_.goals.size())) {
            finish(RunOutcome::kSucceeded, "");
            break;
          }
        } else {
          finish(RunOutcome::kFailed, "the navigator believed it reached goal " + std::to_string(goal_index) +
                                          " but the robot is " + std::to_string(exy) + " m / " + std::to_string(eyaw) +
                                          " rad from it (localisation error)");
          break;
        }
      }
      if (exec.state == nav::ExecutiveState::kFailed) {
        finish(RunOutcome::kFailed, std::string("navigation failed: ") + nav::ToString(exec.outcome) + " (" +
                                        navigator_->executive().last_reason() + ")");
        break;
      }
      if (options_.realtime || sim_->controller().RequiresRealtime()) {
        const double ahead = (sim_->time() - t_start) - Seconds(Clock::now() - wall_start);
        if (ahead > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
      }
      if (options_.pipelined) pending.emplace(std::move(next), sim_->ControllerState().base_in_world, sim_->time());
    }
  } catch (const std::exception& e) {
    finish(RunOutcome::kFailed, std::string("internal error: ") + e.what());
    sim_->controller().Stop(sim_->time());
  }
  sim_->controller().Stop(sim_->time());  // a real robot must not walk on after the run
  m.sim_time_s = sim_->time() - t_start;
  m.wall_time_s = Seconds(Clock::now() - wall_start);
  m.real_time_factor = m.wall_time_s > 0.0 ? m.sim_time_s / m.wall_time_s : 0.0;
  m.path_length_m = sim_->safety().path_length();
  m.min_clearance_m = sim_->safety().min_clearance();
  m.collisions = sim_->safety().collisions();
  m.robot_at_fault = sim_->safety().robot_at_fault();
  m.obstacle_at_fault = sim_->safety().obstacle_at_fault();
  m.pedestrians = sim_->pedestrian_metrics();
  const nav::ExecutiveCounters& c = navigator_->executive().counters();
  m.replans = c.replans;
  m.recoveries = c.recoveries;
  if (!scenario_.goals.empty()) {
    const Pose2D& goal = scenario_.goals[std::max(goal_index, 0)].pose;
    const Pose2D p = sim_->controller().PlanarPose();
    m.final_xy_error_m = Distance(p, goal);
    m.final_yaw_error_rad = std::abs(AngleDiff(p.yaw, goal.yaw));
  }
  m.localization.ate_rmse_m = loc.Rmse();
  const auto drift_pct = [&](double error) { return m.path_length_m > 0.5 ? 100.0 * error / m.path_length_m : 0.0; };
  const Pose2D true_end = ToPose2D(sim_->ControllerState().base_in_world);
  m.localization.final_drift_pct = drift_pct(Distance(navigator_->EstimatedPose(), true_end));
  m.localization.odometry_only_drift_pct = drift_pct(Distance(navigator_->OdometryOnlyPose(), true_end));
  const localization::Localizer& localizer = navigator_->localizer();
  m.localization.degenerate_sweep_fraction =
      localizer.sweeps() > 0 ? static_cast<double>(localizer.degenerate_sweeps()) / localizer.sweeps() : 0.0;
  m.localization.rejected_fixes = localizer.rejected_fixes();
  m.timing_ms = timing.Summaries();
  return m;
}

}  // namespace bipednav::sim
