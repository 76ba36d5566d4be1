// Localisation accuracy of an odometry trajectory against ground truth, for the metrics file's
// "localization" block (docs/metrics.md: ate_rmse_m, final_drift_pct) and the odometry tests.
//   ATE RMSE      = sqrt(mean_k |p_est,k - p_gt,k|^2)  (no alignment beyond `align_first`)
//   final drift   = |p_est,N - p_gt,N|, as a percentage of the ground-truth path length.
// Positions in m; both trajectories sampled at the same instants, in the same frame (use
// LidarOdometryConfig::initial_base_in_odom = the true start pose, or align_first).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "nav/common/result.hpp"

namespace bipednav::odometry {

struct TrajectoryMetrics {
  double ate_rmse_m = 0.0;
  double max_error_m = 0.0;
  double final_error_m = 0.0;
  double distance_travelled_m = 0.0;  // ground-truth path length
  double final_drift_pct = 0.0;       // 100 * final_error / distance (0 if it did not move)
  double final_yaw_error_rad = 0.0;
  int samples = 0;
};

struct TrajectoryMetricsOptions {
  bool planar = true;        // compare x, y only (the navigator's 2-D pose); false: x, y, z
  bool align_first = false;  // re-anchor the estimate so its first pose equals the truth's
};

Result<TrajectoryMetrics> ComputeTrajectoryMetrics(const std::vector<Eigen::Isometry3d>& estimate,
                                                   const std::vector<Eigen::Isometry3d>& ground_truth,
                                                   const TrajectoryMetricsOptions& options = {});

}  // namespace bipednav::odometry
