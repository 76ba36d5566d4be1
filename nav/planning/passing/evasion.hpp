// Evasion: getting out of a walking pedestrian's way. Stop in time (stop_in_time.hpp) keeps the
// robot from walking into people, but a robot that stops, waits or turns in place can still be
// walked into: scripted pedestrians never give way, and real ones sometimes do not look. This
// filter runs after it, on the command that will be sent.
//
// Threat. A mover walking at least `min_mover_speed` threatens the robot when its straight track
// (constant velocity, o + v t, 0 ≤ t ≤ min(threat_time, horizon)) comes within r + r_m +
// safe_gap of where the robot stands now: standing still would get it walked into.
//
// Prediction. A command u = (vx, vy, wz) (body frame) is rolled out over the horizon in steps of
// `step`: for `reaction_time` the robot keeps its measured velocity, then each axis moves towards
// u at `accel` (m/s², translation) and `accel_theta` (rad/s²), and the pose integrates the body
// velocity (unicycle, plus vy when the robot may sidestep). Every mover is predicted at constant
// velocity; one slower than `min_mover_speed` stands where it is. The gap at time t is
// min over movers of |p(t) − o_m(t)| − r − r_m. The rollout ends at the first touch (gap < 0: the
// straight-line prediction would carry the mover through the robot after it) and records that
// touch time, the first time within safe_gap (contact time; both infinite if none), the smallest
// gap, and the robot's largest speed towards the nearest mover while within `blame_gap` of it
// once the command has taken effect (its closing speed). A rollout is invalid when the footprint
// circle at a predicted centre covers more lethal cells of the costmap (walls, static obstacles;
// movers cleared) than it does where the robot stands now (none when it is clear; a robot
// already touching may move along or away, not further in).
//
// Choice. With no threat, or when the command's own rollout neither comes within safe_gap nor
// closes on a mover, the command is kept. So it is while the robot walks at `standing_speed` or
// faster, unless the previous cycle was already escaping: a walking robot is stop in time's,
// which keeps it from walking into people; the robot that gets walked into is one that stands,
// waits or turns in place. Otherwise candidates (vx ∈ {−v_back, −v_back/2, 0, v/4, v/2, 3v/4,
// v}, wz ∈ {−w, −w/2, 0, w/2, w}, vy ∈ {−v_y, 0, v_y} when sidestepping is allowed; the limits
// are the local planner's) are rolled out. The best valid one does not walk into a mover (its
// closing speed is below `blame_speed`, the metrics' fault threshold: if a touch cannot be
// escaped, the robot at least stands or moves away; if every candidate closes, the slowest),
// then touches last, then comes within safe_gap last, then keeps the largest smallest gap, then
// is nearest the command (among equal escapes the one closest to what the planner wanted, the
// same from cycle to cycle). An escape that closes on a mover is never taken; another replaces
// the command when the command closes on a mover, or the escape touches or comes within safe_gap
// at least `min_gain` later.
// World (odometry) frame for positions and mover velocities; commands are body frame.
#pragma once

#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"
#include "nav/planning/passing/passing_decision.hpp"

namespace bipednav::planning {

struct EvasionConfig {
  double threat_time = 2.0;      // s; a mover threatens when it would reach the standing robot this soon
  double horizon = 3.0;          // s, movers and robot predicted this far (threats too, if shorter than threat_time)
  double step = 0.1;             // s, rollout step
  double safe_gap = 0.1;         // m between footprint and mover surface that counts as contact
  double min_mover_speed = 0.15; // m/s; slower movers stand (they never threaten)
  double reaction_time = 0.35;   // s before a new command takes effect (a copy of stop in time's: nav.passing.reaction_time)
  double accel = 0.6;            // m/s², speed change counted on (a copy of stop in time's braking: nav.passing.brake_decel)
  double accel_theta = 1.0;      // rad/s², turn-rate change counted on
  double blame_gap = 0.5;        // m; this near a mover the robot may not move towards it
  double blame_speed = 0.02;     // m/s; closing faster within blame_gap walks into the mover (the metrics' fault threshold)
  double standing_speed = 0.1;   // m/s; a robot walking faster (and not already escaping) is left to stop in time
  double min_gain = 0.2;         // s an escape must delay the touch or the approach within safe_gap by to replace the command
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const EvasionConfig& config);

/// The robot's limits the candidates are drawn from (the local planner's).
struct EvasionLimits {
  double robot_radius = 0.3;         // m, footprint circle
  double max_vel_x = 0.5;            // m/s forward
  double max_vel_x_backwards = 0.2;  // m/s backwards (positive)
  double max_vel_y = 0.0;            // m/s sideways; 0: no sidestep candidates
  double max_vel_theta = 1.0;        // rad/s
};

/// One command's rollout (header comment, Prediction).
struct EvasionRollout {
  double touch_time = 0.0;    // s, first gap < 0; +infinity when none within the horizon (the rollout ends there)
  double contact_time = 0.0;  // s, first gap < safe_gap; +infinity when none
  double min_gap = 0.0;       // m, smallest gap until the rollout ends (may be negative)
  double robot_closing = 0.0; // m/s, largest speed towards the nearest mover within blame_gap after reaction_time (0 if never near)
  bool valid = true;          // false: it enters a wall or static obstacle
};

struct EvasionResult {
  Twist2D command;             // the command to send, body frame
  bool threatened = false;     // a mover's track reaches the robot where it stands
  bool evading = false;        // the command was replaced by an escape
  int threat_mover = -1;       // id of the nearest threatening mover (earliest reach), −1 if none
  EvasionRollout planned;      // the given command's rollout (when threatened)
  EvasionRollout chosen;       // the sent command's rollout (when threatened)
};

class Evasion {
 public:
  static Result<Evasion> Create(const EvasionConfig& config);

  /// The command, or an escape from a mover that would walk into the robot (header comment).
  /// `measured` is the robot's body-frame velocity now; `costmap` (may be null: no static
  /// check) should hold walls and static obstacles without the movers; `evading_before`: the
  /// previous control cycle sent an escape (it continues although the robot now walks).
  EvasionResult Filter(const Pose2D& pose, const Twist2D& measured, const Twist2D& command,
                       const std::vector<Mover>& movers, const EvasionLimits& limits,
                       const CostGrid* costmap, bool evading_before) const;
  /// The rollout of `command` (header comment, Prediction).
  EvasionRollout Rollout(const Pose2D& pose, const Twist2D& measured, const Twist2D& command,
                         const std::vector<Mover>& movers, double robot_radius, const CostGrid* costmap) const;
  const EvasionConfig& config() const { return config_; }

 private:
  explicit Evasion(const EvasionConfig& c) : config_(c) {}
  EvasionConfig config_;
};

}  // namespace bipednav::planning
