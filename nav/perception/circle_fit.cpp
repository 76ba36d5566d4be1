#include "nav/perception/circle_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace bipednav::perception {

void CircleMoments::Add(const Eigen::Vector2d& p) {
  const double x = p.x() - reference_.x(), y = p.y() - reference_.y(), w = x * x + y * y;
  ++n_;
  sx_ += x;
  sy_ += y;
  sxx_ += x * x;
  sxy_ += x * y;
  syy_ += y * y;
  sxw_ += x * w;
  syw_ += y * w;
  sw_ += w;
  sww_ += w * w;
}

std::optional<Circle> FitCircle(const CircleMoments& m) {
  if (m.n_ < 3) return std::nullopt;
  const double n = static_cast<double>(m.n_);
  Eigen::Matrix3d a;
  a << m.sxx_, m.sxy_, m.sx_, m.sxy_, m.syy_, m.sy_, m.sx_, m.sy_, n;
  const Eigen::Vector3d rhs(m.sxw_, m.syw_, m.sw_);
  // Scale of the determinant: the product of the diagonal (all terms are sums of squares).
  const double scale = std::abs(a(0, 0) * a(1, 1) * a(2, 2));
  if (!(scale > 0.0) || !(std::abs(a.determinant()) > 1e-12 * scale)) return std::nullopt;
  const Eigen::Vector3d abc = a.ldlt().solve(rhs);
  if (!abc.allFinite()) return std::nullopt;
  const Eigen::Vector2d c(0.5 * abc(0), 0.5 * abc(1));
  const double r2 = abc(2) + c.squaredNorm();
  if (!(r2 > 0.0)) return std::nullopt;
  Circle out;
  out.centre = m.reference_ + c;
  out.radius = std::sqrt(r2);
  // Σ (w − A x − B y − C)² from the sums; |p − c|² − R² ≈ 2 R (|p − c| − R) near the circle.
  const double sse = m.sww_ - 2.0 * (abc(0) * m.sxw_ + abc(1) * m.syw_ + abc(2) * m.sw_) +
                     abc.dot(a * abc);
  out.rms = std::sqrt(std::max(0.0, sse) / n) / (2.0 * out.radius);
  return out;
}

}  // namespace bipednav::perception
