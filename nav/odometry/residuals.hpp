// LOAM's point-to-line and point-to-plane distances (Zhang & Singh 2014, Eqs. 2 and 3) with
// analytic Jacobians with respect to a pose increment x = [phi; t] (rotation vector, rad, and
// translation, m), where a source point p maps to q = Exp(phi) p + t and
//   dq/dphi = -Exp(phi) [p]x Jr(phi),   dq/dt = I   (Jr: right Jacobian of SO(3)).
// The target geometry (line point a, unit direction u; plane unit normal n and offset d) is
// expressed in the same frame as q.
#pragma once

#include <Eigen/Core>

#include "nav/odometry/so3.hpp"

namespace bipednav::odometry {

using Jacobian3x6 = Eigen::Matrix<double, 3, 6>;
using Jacobian1x6 = Eigen::Matrix<double, 1, 6>;

/// Point-to-line: r = (I - u u^T)(q - a), a 3-vector orthogonal to u whose norm is LOAM's d_E.
struct LineResidual {
  Eigen::Vector3d p;  // source point
  Eigen::Vector3d a;  // a point of the target line
  Eigen::Vector3d u;  // unit direction of the target line
};

/// Point-to-plane: r = n^T q + d, LOAM's signed d_H.
struct PlaneResidual {
  Eigen::Vector3d p;  // source point
  Eigen::Vector3d n;  // unit normal of the target plane
  double d = 0.0;     // plane offset: n^T y + d = 0 on the plane
};

/// Rotation and its derivative factor for one increment, shared by all residuals.
struct IncrementLinearization {
  explicit IncrementLinearization(const Vector6d& x);
  Eigen::Matrix3d R;     // Exp(phi)
  Eigen::Matrix3d Jr;    // Jr(phi)
  Eigen::Vector3d t;
  Eigen::Vector3d Map(const Eigen::Vector3d& p) const { return R * p + t; }
  /// dq/dx (3x6) for source point p.
  Jacobian3x6 PointJacobian(const Eigen::Vector3d& p) const;
};

Eigen::Vector3d EvaluateLine(const LineResidual& r, const IncrementLinearization& lin, Jacobian3x6* J);
double EvaluatePlane(const PlaneResidual& r, const IncrementLinearization& lin, Jacobian1x6* J);

}  // namespace bipednav::odometry
