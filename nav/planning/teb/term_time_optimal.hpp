// Time-optimality term of Rösmann et al.: weight_optimaltime · Σ_k ΔT_k²
// (docs/architecture.md).
#pragma once

#include <Eigen/Core>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"

namespace bipednav::planning {

struct TimeOptimalTerm {
  double weight = 1.0;

  /// Returns the cost; adds its gradient w.r.t. band.b to *grad when grad is not null.
  double Evaluate(const Band& band, const BandKinematics& /*kin*/, Eigen::VectorXd* grad) const {
    double f = 0.0;
    for (int k = 0; k < band.NumSegments(); ++k) {
      const double dt = band.Dt(k);
      f += weight * dt * dt;
      if (grad) (*grad)[4 * k + 3] += 2.0 * weight * dt;
    }
    return f;
  }
};

}  // namespace bipednav::planning
