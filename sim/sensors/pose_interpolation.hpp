// Interpolation of rigid poses: linear in translation, slerp in rotation. s in [0, 1].
#pragma once

#include <Eigen/Geometry>

namespace bipednav::sim {

inline Eigen::Isometry3d InterpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = (1.0 - s) * a.translation() + s * b.translation();
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  out.linear() = qa.slerp(s, qb).toRotationMatrix();
  return out;
}

}  // namespace bipednav::sim
