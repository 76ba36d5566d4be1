// How the robot behaved around people (the metrics' `pedestrians` object and the collision fault
// split). Pedestrians are the scenario's moving obstacles (those with `motion`); distances are
// planar, between the robot's footprint circle (kRobotFootprintRadius around the base) and the
// pedestrian's surface (cylinder radius, or half the box diagonal):
//   d = |p_robot − p_ped| − r_robot − r_ped   (m; negative when the circles overlap).
// Per sample (sim step dt), with the nearest pedestrian's d:
//   time_in_intimate_space_s += dt if d < 0.45 m, time_in_personal_space_s += dt if d < 1.2 m
//   (Hall's proxemic zones), time_stopped_s += dt if the robot's planar speed < 0.05 m/s;
//   min_distance_m = min d;
//   min_time_to_collision_s = min over pedestrians of the constant-velocity time to contact
//   TTC = smallest t >= 0 with |Δp + Δv t| = r_robot + r_ped (Δp = p_ped − p_robot,
//   Δv = v_ped − v_robot), +inf when they are not on a collision course (0 when touching).
// Fault of a collision (judged at the first contact of an episode, ContactFault): with n the unit
// direction from the robot's centre to the nearest point of the touched obstacle or wall, the
// robot is at fault when its own velocity towards it, v_robot · n, is at least 0.02 m/s (it was
// walking into it); otherwise (standing still or moving away) the obstacle is at fault.
// Frame: world; units m, s.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "sim/metrics/pedestrian_metrics.hpp"
#include "sim/scenario/obstacle_motion.hpp"

namespace bipednav::sim {

enum class Fault { kRobot, kObstacle };

/// Smallest t >= 0 with |dp + dv t| = radius (0 if already within; +inf if never).
double TimeToCollision(const Eigen::Vector2d& dp, const Eigen::Vector2d& dv, double radius);

/// The fault of a contact of the robot at `robot` moving with `velocity` (world, m/s): against
/// the nearest present obstacle (states in scenario order) or wall.
Fault ContactFault(const Scenario& scenario, const std::vector<ObstacleState>& states, const Eigen::Vector2d& robot,
                   const Eigen::Vector2d& velocity);

class SocialMetricsMonitor {
 public:
  static constexpr double kIntimateSpace = 0.45;  // m
  static constexpr double kPersonalSpace = 1.2;   // m
  static constexpr double kStoppedSpeed = 0.05;   // m/s
  SocialMetricsMonitor(const Scenario& scenario, double robot_radius);

  /// One sample covering `dt` seconds: the robot's position and velocity (world) and the
  /// obstacles' states (scenario order).
  void Sample(double dt, const Eigen::Vector2d& robot, const Eigen::Vector2d& velocity,
              const std::vector<ObstacleState>& states);
  const PedestrianMetrics& metrics() const { return metrics_; }

 private:
  const Scenario& scenario_;
  double robot_radius_;
  std::vector<std::size_t> pedestrians_;  // scenario indices
  std::vector<double> radius_;            // their planar radii
  PedestrianMetrics metrics_;
};

}  // namespace bipednav::sim
