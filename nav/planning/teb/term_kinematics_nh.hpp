// Non-holonomic arc constraint of Rösmann et al. (differential drive): consecutive poses lie on
// a common circular arc, i.e. ‖(h_k + h_{k+1}) × d_k‖ = 0 with h = (cos β, sin β) and
// d_k = p_{k+1} − p_k. Residual e_k = (cos β_k + cos β_{k+1}) d_y − (sin β_k + sin β_{k+1}) d_x,
// cost weight_kinematics_nh · Σ e_k².
#pragma once

#include <Eigen/Core>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"

namespace bipednav::planning {

struct KinematicsNhTerm {
  double weight = 1000.0;

  /// Residual of segment k (m); used by tests and by the term.
  static double Residual(const Band& band, int k);
  double Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const;
};

}  // namespace bipednav::planning
