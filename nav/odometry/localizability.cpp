#include "nav/odometry/localizability.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <algorithm>
#include <cstdio>

#include "nav/odometry/robust_kernel.hpp"


namespace bipednav::odometry {
namespace {

// x = B y for y = [t.h1, t.h2, L phi.up, L phi.h1, L phi.h2, t.up] (see the header).
Matrix6d Basis(const Eigen::Vector3d& h1, const Eigen::Vector3d& h2, const Eigen::Vector3d& up, double L) {
  Matrix6d B = Matrix6d::Zero();
  B.block<3, 1>(3, 0) = h1;
  B.block<3, 1>(3, 1) = h2;
  B.block<3, 1>(0, 2) = up / L;
  B.block<3, 1>(0, 3) = h1 / L;
  B.block<3, 1>(0, 4) = h2 / L;
  B.block<3, 1>(3, 5) = up;
  return B;
}

// For each planar direction v_k (columns of V, y_p coordinates): the information of the residual
// rows aligned with it, sum w (j.v)^2 over rows j (planar part of the row in y coordinates)
// with |j.v| >= alignment_cos |j|. A wall's rows are nearly orthogonal to the direction along
// it; their fitted normals' noise tilts add a little information along it, which this leaves out.
Eigen::Vector3d AlignedInformation(const RegistrationProblem& problem, const Vector6d& x, const LmConfig& lm,
                                   const Matrix6d& B, const Eigen::Matrix3d& V, double alignment_cos) {
  const IncrementLinearization lin(x);
  const Eigen::Matrix<double, 6, 3> Bp = B.leftCols<3>();
  const double c2 = alignment_cos * alignment_cos;
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  const auto add = [&](const Jacobian1x6& j, double w) {
    const Eigen::RowVector3d jp = j * Bp;
    const double n2 = jp.squaredNorm();
    if (!(n2 > 0.0)) return;
    for (int k = 0; k < 3; ++k) {
      const double d = jp.dot(V.col(k));
      if (d * d >= c2 * n2) out(k) += w * d * d;
    }
  };
  Jacobian3x6 J3;
  Jacobian1x6 J1;
  for (const LineResidual& l : problem.lines) {
    const double w = RobustWeight(lm.kernel, EvaluateLine(l, lin, &J3).norm(), lm.kernel_scale);
    for (int r = 0; r < 3; ++r) add(J3.row(r), w);
  }
  for (const PlaneResidual& p : problem.planes) add(J1, RobustWeight(lm.kernel, std::abs(EvaluatePlane(p, lin, &J1)), lm.kernel_scale));
  return out;
}

}  // namespace

Localizability AnalyseLocalizability(const RegistrationProblem& problem, const Vector6d& x, const Matrix6d& H,
                                     const Eigen::Vector3d& up_in, const LmConfig& lm, const LocalizabilityConfig& config) {
  Localizability out;
  out.up = up_in.normalized();
  // Levelled LiDAR axes (the LiDAR's x axis projected on the horizontal plane).
  Eigen::Vector3d h1 = Eigen::Vector3d::UnitX() - out.up.x() * out.up;
  if (h1.norm() < 1e-6) h1 = Eigen::Vector3d::UnitY() - out.up.y() * out.up;
  out.h1 = h1.normalized();
  out.h2 = out.up.cross(out.h1);

  // 1. H: the normal matrix (robust weights), as the LM step uses it.

  // 2. Gravity-aligned, length-scaled coordinates.
  const Matrix6d B = Basis(out.h1, out.h2, out.up, config.rotation_length_scale);
  const Matrix6d Hy = B.transpose() * H * B;
  const Eigen::Matrix3d Hpp = Hy.topLeftCorner<3, 3>();
  const Eigen::Matrix3d Hpn = Hy.topRightCorner<3, 3>();
  Eigen::Matrix3d Hnn = Hy.bottomRightCorner<3, 3>();

  // 4. Vertical directions.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> vert(Hnn);
  Matrix6d Py = Matrix6d::Identity();
  for (int i = 0; i < 3; ++i) {
    if (vert.eigenvalues()(i) >= config.min_information) continue;
    out.vertical_degenerate = true;
    Vector6d w = Vector6d::Zero();
    w.tail<3>() = vert.eigenvectors().col(i);
    Py -= w * w.transpose();
  }

  // 3. Planar information: Schur complement of the nuisance block (regularised).
  Hnn.diagonal().array() += 1e-9 * std::max(Hnn.trace(), 1.0);
  const Eigen::Matrix3d Lambda = Hpp - Hpn * Eigen::LDLT<Eigen::Matrix3d>(Hnn).solve(Hpn.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (Lambda + Lambda.transpose()));
  // 5. Aligned information of each eigen-direction (see the header).
  const Eigen::Vector3d aligned = AlignedInformation(problem, x, lm, B, eig.eigenvectors(), config.alignment_cos);
  // Weak directions first (ascending eigenvalue within each group).
  int order[3] = {0, 1, 2};
  bool weak[3];
  for (int i = 0; i < 3; ++i) weak[i] = eig.eigenvalues()(i) < config.min_information || aligned(i) < config.min_information;
  std::stable_sort(order, order + 3, [&](int a, int b) { return weak[a] && !weak[b]; });
  for (int k = 0; k < 3; ++k) {
    const int i = order[k];
    const Eigen::Vector3d v = eig.eigenvectors().col(i);
    out.eigenvalues(k) = eig.eigenvalues()(i);
    out.aligned_information(k) = aligned(i);
    out.eigenvectors.col(k) = v;
    if (!weak[i]) {
      out.planar_information += eig.eigenvalues()(i) * v * v.transpose();
      continue;
    }
    ++out.weak_directions;
    Vector6d w = Vector6d::Zero();
    w.head<3>() = v;
    Py -= w * w.transpose();
  }
  out.degenerate = out.weak_directions > 0;
  out.projection = B * Py * B.inverse();
  return out;
}

Localizability FewFeatures(int found, const LocalizabilityConfig& config) {
  Localizability d;
  d.degenerate = true;
  d.vertical_degenerate = true;
  d.weak_directions = 3;
  d.projection.setZero();
  d.reason = "few features: " + std::to_string(found) + " correspondences < " + std::to_string(config.min_correspondences);
  return d;
}

std::string DescribeWeakDirections(const Localizability& l, double heading) {
  if (l.weak_directions == 0) return "";
  if (l.weak_directions == 3) return "x, y, yaw";
  std::string out;
  int translations = 0;
  for (int i = 0; i < l.weak_directions; ++i) {  // eigenvalues ascend: the weak ones come first
    const Eigen::Vector3d v = l.eigenvectors.col(i);
    std::string name;
    if (v(2) * v(2) > 0.8) {
      name = "yaw";
    } else {
      const double angle = std::atan2(v(1), v(0)) + heading;
      // A direction and its opposite are the same: fold into [0, 180) degrees.
      long deg = std::lround(angle * 180.0 / M_PI) % 180;
      if (deg < 0) deg += 180;
      char buf[48];
      std::snprintf(buf, sizeof(buf), "along %ld deg%s", deg, v(2) * v(2) > 0.2 ? " with yaw" : "");
      name = buf;
      ++translations;
    }
    out += (out.empty() ? "" : ", ") + name;
  }
  if (l.weak_directions == 2 && translations == 2) return "x, y";
  return out;
}

}  // namespace bipednav::odometry
