#include "nav/navigator/loam_fix_gate.hpp"

#include <cmath>

#include "nav/common/planar_projection.hpp"

namespace bipednav::nav {

namespace {

Eigen::Isometry3d Planar(const Pose2D& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
  return t;
}

}  // namespace

std::optional<Eigen::Isometry3d> LoamFixGate::Check(const Eigen::Isometry3d& loam_fix,
                                                    const Eigen::Isometry3d& predicted) {
  const Eigen::Isometry3d corrected = anchor_ * loam_fix;
  const Pose2D c = ToPose2D(corrected);
  const Pose2D p = ToPose2D(predicted);
  const bool xy_jump = max_xy_ > 0.0 && std::hypot(c.x - p.x, c.y - p.y) > max_xy_;
  const bool yaw_jump = max_yaw_ > 0.0 && std::fabs(AngleDiff(c.yaw, p.yaw)) > max_yaw_;
  if (!xy_jump && !yaw_jump) return corrected;
  anchor_ = Planar(p) * Planar(ToPose2D(loam_fix)).inverse();
  ++rejected_;
  return std::nullopt;
}

}  // namespace bipednav::nav
