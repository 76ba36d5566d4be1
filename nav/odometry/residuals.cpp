#include "nav/odometry/residuals.hpp"

namespace bipednav::odometry {

IncrementLinearization::IncrementLinearization(const Vector6d& x)
    : R(ExpSO3(x.head<3>())), Jr(RightJacobianSO3(x.head<3>())), t(x.tail<3>()) {}

Jacobian3x6 IncrementLinearization::PointJacobian(const Eigen::Vector3d& p) const {
  Jacobian3x6 J;
  J.leftCols<3>() = -R * Hat(p) * Jr;
  J.rightCols<3>().setIdentity();
  return J;
}

Eigen::Vector3d EvaluateLine(const LineResidual& r, const IncrementLinearization& lin, Jacobian3x6* J) {
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - r.u * r.u.transpose();
  const Eigen::Vector3d q = lin.Map(r.p);
  if (J) *J = P * lin.PointJacobian(r.p);
  return P * (q - r.a);
}

double EvaluatePlane(const PlaneResidual& r, const IncrementLinearization& lin, Jacobian1x6* J) {
  const Eigen::Vector3d q = lin.Map(r.p);
  if (J) *J = r.n.transpose() * lin.PointJacobian(r.p);
  return r.n.dot(q) + r.d;
}

}  // namespace bipednav::odometry
