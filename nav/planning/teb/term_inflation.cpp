#include "nav/planning/teb/term_inflation.hpp"

#include "nav/planning/teb/penalty.hpp"

namespace bipednav::planning {

double InflationTerm::Evaluate(const Band& band, const BandKinematics& /*kin*/, Eigen::VectorXd* grad) const {
  double f = 0.0;
  for (const PoseObstaclePair& pr : pairs) {
    const double lim = inflation_dist + pr.radius;  // no penalty beyond: skip the sqrt
    if ((band.Position(pr.pose) - pr.center).squaredNorm() >= lim * lim) continue;
    Eigen::Vector2d dd;
    const double d = SurfaceDistance(band.Position(pr.pose), pr.center, pr.radius, &dd);
    const Penalty p = PenaltyBelow(d, inflation_dist, 0.0);
    if (p.e == 0.0) continue;
    f += weight * p.e * p.e;
    if (grad) grad->segment<2>(4 * pr.pose) += (2.0 * weight * p.e * p.de) * dd;
  }
  return f;
}

}  // namespace bipednav::planning
