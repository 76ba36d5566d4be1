#include "nav/planning/teb/term_kinematics_nh.hpp"

#include <cmath>

namespace bipednav::planning {

double KinematicsNhTerm::Residual(const Band& band, int k) {
  const double dx = band.X(k + 1) - band.X(k);
  const double dy = band.Y(k + 1) - band.Y(k);
  const double ca = std::cos(band.Theta(k)) + std::cos(band.Theta(k + 1));
  const double sa = std::sin(band.Theta(k)) + std::sin(band.Theta(k + 1));
  return ca * dy - sa * dx;
}

double KinematicsNhTerm::Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const {
  double f = 0.0;
  for (int k = 0; k < band.NumSegments(); ++k) {
    const double dx = band.X(k + 1) - band.X(k);
    const double dy = band.Y(k + 1) - band.Y(k);
    const double c0 = kin.cos[k], s0 = kin.sin[k];
    const double c1 = kin.cos[k + 1], s1 = kin.sin[k + 1];
    const double e = (c0 + c1) * dy - (s0 + s1) * dx;
    f += weight * e * e;
    if (!grad) continue;
    const double g = 2.0 * weight * e;
    const int i = 4 * k;
    (*grad)[i + 0] += g * (s0 + s1);
    (*grad)[i + 1] += g * -(c0 + c1);
    (*grad)[i + 2] += g * (-s0 * dy - c0 * dx);
    (*grad)[i + 4] += g * -(s0 + s1);
    (*grad)[i + 5] += g * (c0 + c1);
    (*grad)[i + 6] += g * (-s1 * dy - c1 * dx);
  }
  return f;
}

}  // namespace bipednav::planning
