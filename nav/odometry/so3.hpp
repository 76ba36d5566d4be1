// Rotation-vector (axis-angle) helpers for the 6-DoF pose increments solved by the LOAM
// Levenberg–Marquardt steps. A pose increment is x = [phi; t] (phi: rotation vector in rad,
// t: translation in m) acting on a point p as  q = Exp(phi) p + t.
#pragma once

#include <Eigen/Geometry>

namespace bipednav::odometry {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Skew-symmetric matrix [v]x with [v]x w = v x w.
Eigen::Matrix3d Hat(const Eigen::Vector3d& v);

/// Exponential map of SO(3): rotation vector -> rotation matrix (Rodrigues).
Eigen::Matrix3d ExpSO3(const Eigen::Vector3d& phi);

/// Logarithm of SO(3): rotation matrix -> rotation vector with |phi| <= pi.
Eigen::Vector3d LogSO3(const Eigen::Matrix3d& R);

/// Right Jacobian of SO(3): Exp(phi + d) ~= Exp(phi) Exp(Jr(phi) d) for small d, so that
/// d(Exp(phi) p)/d(phi) = -Exp(phi) [p]x Jr(phi).
Eigen::Matrix3d RightJacobianSO3(const Eigen::Vector3d& phi);

/// The rigid transform of an increment x = [phi; t]: q = Exp(phi) p + t.
Eigen::Isometry3d IncrementToIsometry(const Vector6d& x);

/// Inverse of IncrementToIsometry (rotation vector of the rotation, and its translation).
Vector6d IsometryToIncrement(const Eigen::Isometry3d& T);

/// Constant-velocity scaling of a motion: the rotation vector and the translation of `motion`
/// are both multiplied by `s` (s = 0: identity, s = 1: `motion`). Used to interpolate the
/// sensor pose inside a sweep and to rescale a motion to another time span.
Eigen::Isometry3d ScaleMotion(const Eigen::Isometry3d& motion, double s);

/// Yaw (rotation about +z) of a rotation, atan2(R10, R00), rad.
double YawOf(const Eigen::Matrix3d& R);

}  // namespace bipednav::odometry
