// Minimum obstacle separation ρ_min of Rösmann et al.: for every (pose k, obstacle) pair attached
// to the band, the distance from the robot centre p_k to the obstacle surface
// d = ‖p_k − o‖ − r must stay >= min_obstacle_dist (+ε): e = χ(d ≥ min_obstacle_dist, ε),
// cost weight_obstacle · Σ e². Pairs are attached once per outer iteration (AttachObstacles)
// to the obstacles within reach of each interior pose.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"
#include "nav/planning/teb/obstacle.hpp"

namespace bipednav::planning {

struct PoseObstaclePair {
  int pose = 0;                                      // band pose index
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // obstacle centre, world frame, m
  double radius = 0.0;                               // m
};

/// Pairs (k, obstacle) for interior poses k = 1 … n−2 and the (at most max_per_pose nearest)
/// static obstacles whose surface is within `reach` metres of pose k. Order: by pose, then by
/// surface distance, ties by obstacle index (deterministic).
std::vector<PoseObstaclePair> AttachObstacles(const Band& band, const ObstacleList& obstacles,
                                              double reach, int max_per_pose);

/// Distance d = ‖p − c‖ − r and its gradient w.r.t. p (unit vector; zero at the centre).
double SurfaceDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double r,
                       Eigen::Vector2d* dd_dp);

struct ObstacleTerm {
  double weight = 100.0;            // weight_obstacle
  double min_obstacle_dist = 0.35;  // m
  double epsilon = 0.05;            // m
  std::vector<PoseObstaclePair> pairs;

  double Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const;
};

}  // namespace bipednav::planning
