// Obstacle separation of Rösmann et al. with its inflation buffer, as teb_local_planner's inflated
// obstacle edge (one distance, two residuals): for every (segment k, obstacle) pair attached to
// the band, the distance from the robot centre's path — the segment p_k p_{k+1} — to the
// obstacle surface, d = min_{u∈[0,1]} ‖p_k + u (p_{k+1} − p_k) − o‖ − r,
//   must stay >= min_obstacle_dist (+ε):  e = χ(d ≥ min_obstacle_dist, ε), weight_obstacle · Σ e²
//   should stay >= inflation_dist:        e' = χ(d ≥ inflation_dist, 0),    weight_inflation · Σ e'²
// (the buffer penalises, but does not forbid, passing closer, like the costmap's inflated cells).
// Using the segment rather than the pose alone keeps a long segment from jumping across a small
// obstacle. ∂d/∂p_k = (1 − u*) n, ∂d/∂p_{k+1} = u* n with n the unit vector from the obstacle to
// the closest point (envelope theorem). Pairs are attached once per outer iteration; d is
// computed once per pair for both residuals.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/obstacle.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"

namespace bipednav::planning {

struct SegmentObstaclePair {
  int segment = 0;                                   // band segment k: pose k → pose k+1
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // obstacle centre, world frame, m
  double radius = 0.0;                               // m
};

/// Pairs (k, obstacle) for every segment k = 0 … n−2 and the (at most max_per_segment nearest)
/// static obstacles whose surface is within `reach` metres of the segment. Order: by segment,
/// then by distance, ties by obstacle index (deterministic).
std::vector<SegmentObstaclePair> AttachObstacles(const Band& band, const ObstacleList& obstacles,
                                                 double reach, int max_per_segment);

/// Surface distance from segment a–b to a circle (c, r); optional gradients w.r.t. a and b.
double SegmentSurfaceDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const Eigen::Vector2d& c, double r, Eigen::Vector2d* dd_da,
                              Eigen::Vector2d* dd_db);

/// Distance d = ‖p − c‖ − r and its gradient w.r.t. p (unit vector; zero at the centre).
double SurfaceDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double r,
                       Eigen::Vector2d* dd_dp);

struct ObstacleTerm {
  double weight = 100.0;            // weight_obstacle (0: no hard-ish separation residual)
  double min_obstacle_dist = 0.35;  // m
  double epsilon = 0.05;            // m
  double weight_inflation = 0.5;    // weight_inflation (0: no buffer residual)
  double inflation_dist = 0.6;      // m
  std::vector<SegmentObstaclePair> pairs;

  double Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const;
};

}  // namespace bipednav::planning
