// Via-points (teb_local_planner's via-point edge): points sampled from the global path every
// global_plan_viapoint_sep metres, each attached to its nearest interior band pose k;
// cost weight_viapoint · Σ ‖p_k − q‖².
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"

namespace bipednav::planning {

struct ViaPointPair {
  int pose = 0;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // world frame, m
};

/// Attaches each via-point to the nearest interior pose (none if the band has no interior pose).
std::vector<ViaPointPair> AttachViaPoints(const Band& band, const std::vector<Eigen::Vector2d>& via);

/// Samples a polyline every `sep` metres (excluding its first and last points).
std::vector<Eigen::Vector2d> SampleViaPoints(const std::vector<Eigen::Vector2d>& polyline, double sep);

struct ViaPointTerm {
  double weight = 1.0;  // weight_viapoint
  std::vector<ViaPointPair> pairs;

  double Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const;
};

}  // namespace bipednav::planning
