#include "nav/planning/teb/term_forward_drive.hpp"

#include <cmath>

#include "nav/planning/teb/penalty.hpp"

namespace bipednav::planning {

double ForwardDriveTerm::Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const {
  double f = 0.0;
  for (int k = 0; k < band.NumSegments(); ++k) {
    const double dx = band.X(k + 1) - band.X(k);
    const double dy = band.Y(k + 1) - band.Y(k);
    const double c = kin.cos[k], s = kin.sin[k];
    const Penalty p = PenaltyBelow(dx * c + dy * s, 0.0, 0.0);
    if (p.e == 0.0) continue;
    f += weight * p.e * p.e;
    if (!grad) continue;
    const double g = 2.0 * weight * p.e * p.de;
    const int i = 4 * k;
    (*grad)[i + 0] += -g * c;
    (*grad)[i + 1] += -g * s;
    (*grad)[i + 2] += g * (-dx * s + dy * c);
    (*grad)[i + 4] += g * c;
    (*grad)[i + 5] += g * s;
  }
  return f;
}

}  // namespace bipednav::planning
