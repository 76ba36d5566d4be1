// Analytic Jacobians against central finite differences, and the LM solver on exact
// correspondences.
#include <gtest/gtest.h>

#include <random>

#include "nav/odometry/lm_solver.hpp"
#include "nav/odometry/residuals.hpp"
#include "nav/odometry/so3.hpp"

namespace bipednav::odometry {
namespace {

Vector6d RandomIncrement(std::mt19937_64& rng, double rot, double trans) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6d x;
  for (int i = 0; i < 3; ++i) x(i) = rot * u(rng);
  for (int i = 3; i < 6; ++i) x(i) = trans * u(rng);
  return x;
}

Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

TEST(So3, ExpLogRoundTripAndRightJacobian) {
  std::mt19937_64 rng(1);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d phi = RandomIncrement(rng, 1.5, 0).head<3>();
    EXPECT_LT((LogSO3(ExpSO3(phi)) - phi).norm(), 1e-9);
    const Eigen::Matrix3d Jr = RightJacobianSO3(phi);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d d = 1e-6 * Eigen::Vector3d::Unit(i);
      // Exp(phi + d) = Exp(phi) Exp(Jr d)
      const Eigen::Vector3d lhs = LogSO3(ExpSO3(phi).transpose() * ExpSO3(phi + d)) / 1e-6;
      EXPECT_LT((lhs - Jr.col(i)).norm(), 1e-5) << "phi " << phi.transpose();
    }
  }
  EXPECT_LT((RightJacobianSO3(Eigen::Vector3d::Zero()) - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(So3, ScaleMotionInterpolatesGeodesically) {
  const Vector6d xi = (Vector6d() << 0.0, 0.0, 0.4, 0.2, -0.1, 0.05).finished();
  const Eigen::Isometry3d M = IncrementToIsometry(xi);
  const Eigen::Isometry3d half = ScaleMotion(M, 0.5);
  const Eigen::Matrix3d rot_err = (half * half).linear() - M.linear();
  EXPECT_LT(rot_err.norm(), 1e-12);
  EXPECT_NEAR(YawOf(half.linear()), 0.2, 1e-12);
  EXPECT_LT((ScaleMotion(M, 0.0).matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-12);
}

template <int Rows, typename F>
Eigen::Matrix<double, Rows, 6> NumericJacobian(const F& f, const Vector6d& x) {
  Eigen::Matrix<double, Rows, 6> J;
  const double h = 1e-6;
  for (int i = 0; i < 6; ++i) {
    Vector6d xp = x, xm = x;
    xp(i) += h;
    xm(i) -= h;
    J.col(i) = (f(xp) - f(xm)) / (2 * h);
  }
  return J;
}

TEST(Residuals, PointToLineJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(2);
  for (int k = 0; k < 100; ++k) {
    const LineResidual r{RandomIncrement(rng, 0, 5).tail<3>(), RandomIncrement(rng, 0, 5).tail<3>(), RandomUnit(rng)};
    const Vector6d x = RandomIncrement(rng, 1.5, 1.0);
    Jacobian3x6 J;
    const Eigen::Vector3d value = EvaluateLine(r, IncrementLinearization(x), &J);
    // Independent truth: the distance from the line by its definition.
    const Eigen::Vector3d q = ExpSO3(x.head<3>()) * r.p + x.tail<3>();
    EXPECT_NEAR(value.norm(), (q - r.a).cross(r.u).norm(), 1e-9);
    const auto f = [&](const Vector6d& y) -> Eigen::Vector3d {
      return EvaluateLine(r, IncrementLinearization(y), nullptr);
    };
    EXPECT_LT((NumericJacobian<3>(f, x) - J).norm(), 1e-6 * (1.0 + J.norm()));
  }
}

TEST(Residuals, PointToPlaneJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 100; ++k) {
    const PlaneResidual r{RandomIncrement(rng, 0, 5).tail<3>(), RandomUnit(rng), 0.7};
    const Vector6d x = RandomIncrement(rng, 1.5, 1.0);
    Jacobian1x6 J;
    const double value = EvaluatePlane(r, IncrementLinearization(x), &J);
    const Eigen::Vector3d q = ExpSO3(x.head<3>()) * r.p + x.tail<3>();
    EXPECT_NEAR(value, r.n.dot(q) + 0.7, 1e-12);
    const auto f = [&](const Vector6d& y) -> Eigen::Matrix<double, 1, 1> {
      return Eigen::Matrix<double, 1, 1>(EvaluatePlane(r, IncrementLinearization(y), nullptr));
    };
    EXPECT_LT((NumericJacobian<1>(f, x) - J).norm(), 1e-6 * (1.0 + J.norm()));
  }
}

TEST(Residuals, NormalEquationsMatchFiniteDifferenceGradient) {
  // g = J^T W r is the gradient of the robust cost when weights are the IRLS ones.
  std::mt19937_64 rng(4);
  RegistrationProblem pb;
  for (int k = 0; k < 20; ++k) {
    pb.planes.push_back({RandomIncrement(rng, 0, 3).tail<3>(), RandomUnit(rng), 0.1});
    pb.lines.push_back({RandomIncrement(rng, 0, 3).tail<3>(), RandomIncrement(rng, 0, 3).tail<3>(), RandomUnit(rng)});
  }
  LmConfig cfg;
  for (const RobustKernel kernel : {RobustKernel::kNone, RobustKernel::kHuber, RobustKernel::kCauchy}) {
    cfg.kernel = kernel;
    cfg.kernel_scale = 0.5;
    const Vector6d x = RandomIncrement(rng, 0.3, 0.3);
    const NormalEquations ne = BuildNormalEquations(pb, x, cfg);
    const auto f = [&](const Vector6d& y) -> Eigen::Matrix<double, 1, 1> {
      return Eigen::Matrix<double, 1, 1>(RobustProblemCost(pb, y, cfg));
    };
    const Vector6d num = NumericJacobian<1>(f, x).transpose();
    EXPECT_LT((num - ne.g).norm(), 1e-5 * (1.0 + ne.g.norm())) << static_cast<int>(kernel);
  }
}

TEST(LmSolver, RecoversTransformFromExactCorrespondences) {
  std::mt19937_64 rng(5);
  const Vector6d truth = RandomIncrement(rng, 0.2, 0.3);
  const Eigen::Isometry3d T = IncrementToIsometry(truth);
  RegistrationProblem pb;
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector3d p = RandomIncrement(rng, 0, 4).tail<3>();
    const Eigen::Vector3d q = T * p;
    const Eigen::Vector3d n = RandomUnit(rng);
    pb.planes.push_back({p, n, -n.dot(q)});
    const Eigen::Vector3d u = RandomUnit(rng);
    pb.lines.push_back({p, q + 0.7 * u, u});
  }
  LmConfig cfg;
  cfg.max_iterations = 30;
  const LmSummary s = SolveLm(pb, Vector6d::Zero(), cfg);
  EXPECT_LT((s.x - truth).norm(), 1e-7);
  EXPECT_LT(s.final_cost, 1e-12);
}

}  // namespace
}  // namespace bipednav::odometry
