// Forward-drive preference (teb_local_planner's second kinematic residual): each segment's
// displacement should point along the heading, d_k · h_k >= 0; residual
// e_k = χ(d_k · h_k ≥ 0) (metres driven backwards), cost weight_kinematics_forward_drive · Σ e_k².
#pragma once

#include <Eigen/Core>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"

namespace bipednav::planning {

struct ForwardDriveTerm {
  double weight = 10.0;

  double Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const;
};

}  // namespace bipednav::planning
