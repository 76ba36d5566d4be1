// The states of a scenario's obstacles over a run: scheduled ones (static, waypoints) from
// StateAt(), social_force pedestrians integrated step by step (social_force.hpp) with the other
// pedestrians (reactive and scheduled), the robot, the room walls and the static obstacles.
//
// Per step of dt seconds, for each present social-force pedestrian α after its `start`:
//   e = (goal − r_α)/|goal − r_α|, v⁰ = desired_speed until it comes within kArrival of the
//   goal (then v⁰ = 0 for good: it stands);
//   a = f⁰ + Σ_β w(e, f_αβ) f_αβ + Σ_B f_αB + ξ,
//   β: the other pedestrians and the robot (their velocities give their steps y = v_β Δt; bodies
//      of radius: the pedestrian's cylinder, the robot's footprint, a moving box's half diagonal);
//   B: the four room walls and every present static obstacle (nearest point of its surface);
//   ξ: a random force, each component N(0, fluctuation²), redrawn every kFluctuationPeriod s
//      from a generator seeded by (scenario seed, obstacle index);
//   v ← v + a dt, clipped to max_speed (1.3 v⁰ unless given); r ← r + v dt (semi-implicit Euler).
// All pedestrians see each other's states from the start of the step (order-independent).
// Deterministic for a given seed and step sequence.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "sim/pedestrians/social_force.hpp"
#include "sim/scenario/obstacle_motion.hpp"

namespace bipednav::sim {

class PedestrianCrowd {
 public:
  static constexpr double kArrival = 0.2;            // m from the goal
  static constexpr double kFluctuationPeriod = 0.5;  // s
  /// `robot_radius`: the robot's body radius as an agent (m).
  PedestrianCrowd(const Scenario& scenario, std::uint64_t seed, double robot_radius, const SocialForceParams& params = {});

  /// Advances from the previous time to t (s); the robot at `robot` (m) with velocity
  /// `robot_velocity` (m/s), world frame. The first call only sets the time.
  void Advance(double t, const Eigen::Vector2d& robot, const Eigen::Vector2d& robot_velocity);
  /// Every obstacle's state at the last Advance() time (scenario order).
  const std::vector<ObstacleState>& states() const { return states_; }
  bool has_reactive() const { return !agents_.empty(); }

 private:
  struct Agent {
    std::size_t index;  // scenario obstacle
    Eigen::Vector2d position, velocity = Eigen::Vector2d::Zero();
    bool arrived = false;
    std::mt19937_64 rng;
    Eigen::Vector2d noise = Eigen::Vector2d::Zero();
    double next_noise_time = 0.0;
  };
  Eigen::Vector2d Acceleration(const Agent& a, const Eigen::Vector2d& robot,
                               const Eigen::Vector2d& robot_velocity) const;

  const Scenario& scenario_;
  SocialForceParams params_;
  double robot_radius_;
  std::vector<Agent> agents_;
  std::vector<ObstacleState> states_;
  std::vector<std::size_t> changing_;  // the obstacles whose state depends on time
  double time_ = 0.0;
  bool started_ = false;
};

}  // namespace bipednav::sim
