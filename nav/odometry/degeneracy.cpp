#include "nav/odometry/degeneracy.hpp"

#include <Eigen/Eigenvalues>
#include <cstdio>

namespace bipednav::odometry {

Degeneracy AnalyseDegeneracy(const Matrix6d& H, const DegeneracyConfig& config) {
  Vector6d s;
  s << Eigen::Vector3d::Constant(1.0 / config.rotation_length_scale), Eigen::Vector3d::Ones();
  const Matrix6d Hs = s.asDiagonal() * H * s.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(Hs);
  Degeneracy d;
  d.eigenvalues = eig.eigenvalues();
  Matrix6d mask = Matrix6d::Zero();
  std::string axes;
  for (int i = 0; i < 6; ++i) {
    if (d.eigenvalues(i) >= config.min_eigenvalue) {
      mask(i, i) = 1.0;
      continue;
    }
    ++d.weak_directions;
    const Vector6d v = eig.eigenvectors().col(i);
    const double planar = v(2) * v(2) + v(3) * v(3) + v(4) * v(4);
    if (planar > config.planar_share) {
      d.degenerate = true;
    } else {
      d.vertical_degenerate = true;
    }
    char buf[96];
    std::snprintf(buf, sizeof(buf), "%s%s eigenvalue %.2g", axes.empty() ? "" : ", ",
                  planar > config.planar_share ? "planar" : "vertical", d.eigenvalues(i));
    axes += buf;
  }
  if (d.weak_directions > 0) d.reason = "ill-conditioned LM Hessian: " + axes;
  // Update projection in scaled coordinates, mapped back: P = S V M V^T S^-1.
  const Matrix6d V = eig.eigenvectors();
  d.projection = s.asDiagonal() * V * mask * V.transpose() * s.cwiseInverse().asDiagonal();
  return d;
}

Degeneracy FewFeatures(int found, const DegeneracyConfig& config) {
  Degeneracy d;
  d.degenerate = true;
  d.vertical_degenerate = true;
  d.weak_directions = 6;
  d.projection.setZero();
  d.reason = "few features: " + std::to_string(found) + " correspondences < " +
             std::to_string(config.min_correspondences);
  return d;
}

}  // namespace bipednav::odometry
