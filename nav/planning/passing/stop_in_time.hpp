// Stop in time: the last filter on the local planner's command near tracked movers. Whatever the
// band says, the robot may walk towards a pedestrian only as fast as it can still stop, with the
// pedestrian's own approach counted, before their gap falls below min_gap. A robot that stands
// still when a pedestrian walks into it is not at fault; one that walks into a pedestrian is.
// World (odometry) frame for positions and mover velocities; the command is body frame.
//
// For a mover with centre o, radius r_m and velocity v_m, and the robot at p with radius r:
//   n = (o − p)/|o − p|,  gap g = |o − p| − r − r_m,  robot closing speed c = u·n (u the
//   command in the world frame), mover closing speed w = max(0, −v_m·n) if the mover comes
//   against the robot's motion (v_m·u ≤ −|v_m||u| cos(head_on_angle)) and its straight track
//   comes within r + r_m + min_gap of p (it would walk into a robot standing there), else 0:
//   a mover that passes by, or crosses the robot's way (walking on escapes it; braking would
//   leave the robot standing in its lane), counts only the robot's own approach.
// Braking after reaction_time τ at brake_decel a, the gap shrinks by c τ + c²/(2a) (the robot)
// plus w (τ + c/a) (the mover, while the robot stops). Requiring that to stay within g − min_gap:
//   c²/(2a) + c (τ + w/a) + w τ − (g − min_gap) ≤ 0
//   ⇒ c_max = a (−(τ + w/a) + √((τ + w/a)² + 2 (g − min_gap − w τ)/a)),  0 when g − min_gap ≤ w τ.
// A command with c > c_max for some mover has its translation (vx, vy) scaled by the smallest
// c_max / c; the turn rate is kept (turning away is allowed). The bound holds for a robot moving
// at c; one already closing faster than c_max (its measured velocity: it still decelerates from
// earlier commands) gets no translation at all, so that it brakes now. Movers behind the robot (c ≤ 0)
// never limit it. Sideways motion past a mover is not limited beyond its closing component.
#pragma once

#include <vector>

#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"
#include "nav/planning/passing/passing_decision.hpp"

namespace bipednav::planning {

struct StopInTimeConfig {
  double robot_radius = 0.3;   // m, footprint circle
  double min_gap = 0.1;        // m kept between footprint and mover surface after stopping
  double reaction_time = 0.35; // s before braking starts (control period + walker response)
  double brake_decel = 0.6;    // m/s², the braking counted on (the stand-in walker brakes at up to 0.8)
  double head_on_angle = 0.6;  // rad; a mover moving this close to against the robot counts its approach
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const StopInTimeConfig& config);

struct StopInTimeResult {
  Twist2D command;         // the limited command, body frame
  double scale = 1.0;      // factor applied to (vx, vy): 1 when no mover limits the command
  int limiting_mover = -1; // id of the mover that set the scale, −1 if none
};

class StopInTime {
 public:
  static Result<StopInTime> Create(const StopInTimeConfig& config);

  /// Largest robot closing speed (m/s) at gap g (m) with the mover closing at w (m/s).
  double AllowedClosingSpeed(double gap, double mover_closing_speed) const;
  /// The command limited against every mover (header comment); `measured` is the robot's
  /// body-frame velocity now.
  StopInTimeResult Limit(const Pose2D& pose, const Twist2D& measured, const Twist2D& command,
                         const std::vector<Mover>& movers) const;
  const StopInTimeConfig& config() const { return config_; }

 private:
  explicit StopInTime(const StopInTimeConfig& c) : config_(c) {}
  StopInTimeConfig config_;
};

}  // namespace bipednav::planning
