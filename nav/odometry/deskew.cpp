#include "nav/odometry/deskew.hpp"

#include "nav/odometry/so3.hpp"

namespace bipednav::odometry {
namespace {

// Sensor pose at fraction s of the sweep, re-expressed relative to the end frame.
struct Interpolator {
  Vector6d xi;
  Eigen::Isometry3d end_inv;
  Interpolator(const Eigen::Isometry3d& motion)
      : xi(IsometryToIncrement(motion)), end_inv(motion.inverse()) {}
  Eigen::Vector3d Apply(const Eigen::Vector3d& p, double s) const {
    return end_inv * (IncrementToIsometry(s * xi) * p);
  }
};

}  // namespace

void DeskewToEnd(const Eigen::Isometry3d& motion, double period, FeatureCloud* cloud) {
  const Interpolator f(motion);
  for (FeaturePoint& p : *cloud) {
    const double s = static_cast<double>(p.time_in_sweep) / period;
    p.position = f.Apply(p.position.cast<double>(), s).cast<float>();
  }
}

std::vector<Eigen::Vector3f> DeskewSweepToEnd(const LidarSweep& sweep, const Eigen::Isometry3d& motion) {
  const Interpolator f(motion);
  std::vector<Eigen::Vector3f> out;
  out.reserve(sweep.points.size());
  for (const LidarPoint& p : sweep.points) {
    const double s = static_cast<double>(p.time_in_sweep) / sweep.period;
    out.push_back(f.Apply(p.position.cast<double>(), s).cast<float>());
  }
  return out;
}

void TransformCloud(const Eigen::Isometry3d& T, FeatureCloud* cloud) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  for (FeaturePoint& p : *cloud) p.position = R * p.position + t;
}

}  // namespace bipednav::odometry
