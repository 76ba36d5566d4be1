#include "nav/odometry/trajectory_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "nav/common/pose2d.hpp"
#include "nav/odometry/so3.hpp"

namespace bipednav::odometry {

Result<TrajectoryMetrics> ComputeTrajectoryMetrics(const std::vector<Eigen::Isometry3d>& estimate,
                                                   const std::vector<Eigen::Isometry3d>& ground_truth,
                                                   const TrajectoryMetricsOptions& options) {
  if (estimate.size() != ground_truth.size() || estimate.empty())
    return MakeError("ComputeTrajectoryMetrics: trajectories must be non-empty and of equal length");
  const Eigen::Isometry3d align =
      options.align_first ? ground_truth.front() * estimate.front().inverse() : Eigen::Isometry3d::Identity();
  const auto err = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    Eigen::Vector3d d = a - b;
    if (options.planar) d.z() = 0.0;
    return d.norm();
  };
  TrajectoryMetrics m;
  m.samples = static_cast<int>(estimate.size());
  double sum2 = 0.0;
  for (std::size_t k = 0; k < estimate.size(); ++k) {
    const double e = err((align * estimate[k]).translation(), ground_truth[k].translation());
    sum2 += e * e;
    m.max_error_m = std::max(m.max_error_m, e);
    if (k > 0) m.distance_travelled_m += err(ground_truth[k].translation(), ground_truth[k - 1].translation());
  }
  m.ate_rmse_m = std::sqrt(sum2 / static_cast<double>(estimate.size()));
  const Eigen::Isometry3d last = align * estimate.back();
  m.final_error_m = err(last.translation(), ground_truth.back().translation());
  m.final_drift_pct = m.distance_travelled_m > 0.0 ? 100.0 * m.final_error_m / m.distance_travelled_m : 0.0;
  m.final_yaw_error_rad = std::abs(AngleDiff(YawOf(last.linear()), YawOf(ground_truth.back().linear())));
  return m;
}

}  // namespace bipednav::odometry
