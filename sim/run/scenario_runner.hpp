// Runs one scenario closed-loop: the simulation (world, walker, sensors) and the navigator in one
// process on sim time, goals handed over at their times (each replaces the previous), until the
// last goal is reached (checked against ground truth within the scenario's tolerances), a
// collision happens, the navigator gives up, the controller fails, or `duration` runs out.
// Produces the metrics of docs/metrics.md. Sim time only: runs are deterministic for a seed
// (wall-clock pacing with --realtime changes nothing but the pace).
#pragma once

#include <functional>
#include <memory>

#include "nav/navigator/navigator.hpp"
#include "sim/metrics/run_metrics.hpp"
#include "sim/run/run_options.hpp"

namespace bipednav::sim {

/// Called once per sim step after the navigator ran (rendering, progress); must not change
/// anything the run depends on.
struct StepView {
  const Simulation& sim;
  const nav::Navigator& navigator;
  const nav::ExecutiveOutput& exec;
  int goal_index;  // current goal, -1 before the first
  const SensorOutput& sensors;                    // what the sensors produced this step
  const std::vector<StageTiming>& timings;   // navigator stages that ran this step (ms)
};
using StepObserver = std::function<void(const StepView&)>;

class ScenarioRunner {
 public:
  static Result<std::unique_ptr<ScenarioRunner>> Create(const Scenario& scenario, const RunOptions& options,
                                                        std::unique_ptr<WalkingController> controller);
  /// Runs to the end; never throws. `observer` may be empty.
  RunMetrics Run(const StepObserver& observer = {});

  const Simulation& simulation() const { return *sim_; }

 private:
  ScenarioRunner() = default;

  Scenario scenario_;
  RunOptions options_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<nav::Navigator> navigator_;
};

}  // namespace bipednav::sim
