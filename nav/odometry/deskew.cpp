#include "nav/odometry/deskew.hpp"

#include <algorithm>
#include <cmath>

#include "nav/odometry/so3.hpp"

namespace bipednav::odometry {
namespace {

// Sensor pose at fraction s of the sweep, re-expressed relative to the end frame. The poses are
// tabulated at kBins + 1 evenly spaced fractions and the nearest one is used: at 0.5 rad/s and
// 0.1 s sweeps the rotation error is below 0.1 mrad (0.5 mm at 5 m).
struct Interpolator {
  static constexpr int kBins = 256;
  std::vector<Eigen::Matrix3f> R;
  std::vector<Eigen::Vector3f> t;
  explicit Interpolator(const Eigen::Isometry3d& motion) : R(kBins + 1), t(kBins + 1) {
    const Vector6d xi = IsometryToIncrement(motion);
    const Eigen::Isometry3d end_inv = motion.inverse();
    for (int i = 0; i <= kBins; ++i) {
      const Eigen::Isometry3d T = end_inv * IncrementToIsometry((static_cast<double>(i) / kBins) * xi);
      R[static_cast<std::size_t>(i)] = T.linear().cast<float>();
      t[static_cast<std::size_t>(i)] = T.translation().cast<float>();
    }
  }
  Eigen::Vector3f Apply(const Eigen::Vector3f& p, double s) const {
    // std::lround of x in [0, kBins] (halves away from zero), without the library call:
    // x - trunc(x) is exact here.
    const double x = std::clamp(s, 0.0, 1.0) * kBins;
    long i = static_cast<long>(x);
    if (x - static_cast<double>(i) >= 0.5) ++i;
    return R[static_cast<std::size_t>(i)] * p + t[static_cast<std::size_t>(i)];
  }
};

}  // namespace

void DeskewToEnd(const Eigen::Isometry3d& motion, double period, FeatureCloud* cloud) {
  const Interpolator f(motion);
  for (FeaturePoint& p : *cloud) {
    const double s = static_cast<double>(p.time_in_sweep) / period;
    p.position = f.Apply(p.position, s);
  }
}

std::vector<Eigen::Vector3f> DeskewSweepToEnd(const LidarSweep& sweep, const Eigen::Isometry3d& motion) {
  const Interpolator f(motion);
  std::vector<Eigen::Vector3f> out;
  out.reserve(sweep.points.size());
  for (const LidarPoint& p : sweep.points) {
    const double s = static_cast<double>(p.time_in_sweep) / sweep.period;
    out.push_back(f.Apply(p.position, s));
  }
  return out;
}

void TransformCloud(const Eigen::Isometry3d& T, FeatureCloud* cloud) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  for (FeaturePoint& p : *cloud) p.position = R * p.position + t;
}

}  // namespace bipednav::odometry
