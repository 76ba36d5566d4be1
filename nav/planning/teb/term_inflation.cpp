#include "nav/planning/teb/term_inflation.hpp"

namespace bipednav::planning {

double InflationTerm::Evaluate(const Band& band, const BandKinematics& /*kin*/, Eigen::VectorXd* grad) const {
  return SegmentObstaclePenalty(band, pairs, weight, inflation_dist, 0.0, grad);
}

}  // namespace bipednav::planning
