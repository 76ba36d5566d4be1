// Entry point for simulator-in-the-loop evaluation of the LOAM odometry (issue #4's sim tests
// and the metrics file's "localization" block, DESIGN.md 3.3). Pure accumulator: no I/O.
//
// Intended use by the integrator (the simulator is outside nav/):
//   LidarOdometryConfig cfg;
//   cfg.initial_base_in_odom = <true base pose in the world at the end of the first sweep>;
//       // (scenario robot.start [x, y, yaw] at pelvis height) so that odom == world; or keep
//       // identity and evaluate with TrajectoryMetricsOptions{.align_first = true}.
//   auto odo = LidarOdometry::Create(cfg).value();
//   OdometryEvaluator eval;
//   for each simulated sweep (sensor_to_base set, points in firing order):
//     const OdometryEstimate e = odo.Process(sweep);
//     eval.Add(e, sim.BasePoseInWorld(e.stamp));   // ground truth at the estimate's time
//   metrics["localization"] = {"source": "loam", "ate_rmse_m": m.ate_rmse_m,
//                              "final_drift_pct": m.final_drift_pct}   with m = eval.Metrics()
// Suggested sim test thresholds (paper scenarios, stand-in walker with sway): final drift < 1 %
// of distance, ATE RMSE < 0.05 m, also with a dynamic obstacle crossing the view.
#pragma once

#include <vector>

#include "nav/odometry/lidar_odometry.hpp"
#include "nav/odometry/trajectory_metrics.hpp"

namespace bipednav::odometry {

class OdometryEvaluator {
 public:
  /// `truth_base_in_world`: the true base (pelvis) pose at `estimate.stamp`.
  void Add(const OdometryEstimate& estimate, const Eigen::Isometry3d& truth_base_in_world) {
    estimates_.push_back(estimate.base_in_odom);
    truth_.push_back(truth_base_in_world);
    degenerate_ += estimate.degeneracy.degenerate ? 1 : 0;
  }
  Result<TrajectoryMetrics> Metrics(const TrajectoryMetricsOptions& options = {}) const {
    return ComputeTrajectoryMetrics(estimates_, truth_, options);
  }
  /// Number of estimates flagged degenerate (planar DoF unobservable).
  int degenerate_count() const { return degenerate_; }
  std::size_t size() const { return estimates_.size(); }

 private:
  std::vector<Eigen::Isometry3d> estimates_;
  std::vector<Eigen::Isometry3d> truth_;
  int degenerate_ = 0;
};

}  // namespace bipednav::odometry
