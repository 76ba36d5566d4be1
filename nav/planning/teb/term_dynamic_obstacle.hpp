// Moving obstacles: the obstacle is predicted with constant velocity along the band's time axis,
// o(t_k) = o + v t_k with t_k = Σ_{i<k} ΔT_i, and for every interior pose k
//   e_min = χ(d_k ≥ min_obstacle_dist, ε),  e_infl = χ(d_k ≥ inflation_dist, 0),
// d_k = ‖p_k − o(t_k)‖ − r. Cost Σ weight_dynamic_obstacle e_min² +
// weight_dynamic_obstacle_inflation e_infl². The gradient reaches every ΔT_i with i < k.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"
#include "nav/planning/teb/obstacle.hpp"

namespace bipednav::planning {

struct DynamicObstacleTerm {
  double weight = 100.0;           // weight_dynamic_obstacle
  double weight_inflation = 0.5;   // weight_dynamic_obstacle_inflation
  double min_obstacle_dist = 0.35; // m
  double inflation_dist = 0.6;     // m
  double epsilon = 0.05;           // m
  ObstacleList obstacles;          // the moving ones (velocity != 0)

  double Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const;
};

}  // namespace bipednav::planning
