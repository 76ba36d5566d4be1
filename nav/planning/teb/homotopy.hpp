// Homotopy classes for TEB alternatives (Rösmann et al. optimise trajectories of distinct
// topologies side by side). Obstacles are grouped into clusters that the robot cannot pass
// between; a path's class is identified by its winding signature: for every cluster, the total
// angle (rad) swept by the vector from the cluster centroid to the path as the path runs from
// start to goal. Two paths with the same endpoints are in the same class iff every component
// differs by less than π (passing left vs right of a cluster differs by ≈ 2π − small angles).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/planning/teb/obstacle.hpp"
#include "nav/planning/teb/teb_config.hpp"

namespace bipednav::planning {

struct ObstacleCluster {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // world frame, m
  std::vector<int> members;                            // indices into the obstacle list
};

using HomotopySignature = std::vector<double>;  // one winding angle per cluster, rad

/// Single-linkage clusters: obstacles whose surfaces are closer than link_dist share a cluster
/// (current positions; moving obstacles included). Ordered by smallest member index.
std::vector<ObstacleCluster> ClusterObstacles(const ObstacleList& obstacles, double link_dist);

HomotopySignature WindingSignature(const std::vector<Eigen::Vector2d>& path,
                                   const std::vector<ObstacleCluster>& clusters);

bool SameHomotopyClass(const HomotopySignature& a, const HomotopySignature& b);

/// Smallest distance (m) from a polyline, sampled every 5 cm, to a static obstacle's surface
/// (moving obstacles are skipped: their current position is not where the band meets them).
double PolylineClearance(const std::vector<Eigen::Vector2d>& path, const ObstacleList& obstacles);

/// Candidate initial paths from reference.front() (robot) to reference.back() (local goal):
/// the reference itself first, then for the clusters nearest the reference (closer than
/// homotopy_obstacle_dist, nearest first) a detour passing left and one passing right of each,
/// through a waypoint min_obstacle_dist + margin beyond the cluster's extent normal to the path.
/// At most max_number_classes paths of pairwise distinct class; where the reference cuts through
/// a cluster, the detour of its class replaces it.
std::vector<std::vector<Eigen::Vector2d>> CandidatePaths(
    const std::vector<Eigen::Vector2d>& reference, const ObstacleList& obstacles,
    const std::vector<ObstacleCluster>& clusters, const TebConfig& config);

}  // namespace bipednav::planning
