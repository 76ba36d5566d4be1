// Inflation term (teb_local_planner's inflation edge): a soft buffer beyond ρ_min. For every
// attached (segment, obstacle) pair, e = χ(d ≥ inflation_dist, 0) with d the surface distance of
// term_obstacle.hpp; cost weight_inflation · Σ e². It penalises, but does not forbid, passing
// closer than inflation_dist (like the local costmap's inflated cells).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"
#include "nav/planning/teb/term_obstacle.hpp"

namespace bipednav::planning {

struct InflationTerm {
  double weight = 0.5;         // weight_inflation
  double inflation_dist = 0.6; // m
  std::vector<SegmentObstaclePair> pairs;

  double Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const;
};

}  // namespace bipednav::planning
