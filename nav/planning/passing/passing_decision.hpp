// Time-aware passing: for every tracked mover, whether the robot passes in front of it, passes
// behind it (slows so that it reaches the mover's track after the mover has gone), yields (waits
// at a stand-off before the track), or leaves it to the local planner's lateral avoidance
// (head-on, overtaking, a mover that stands still). The result is a speed limit along the robot's
// route; the local planner keeps choosing the path. World (odometry) frame, metres, seconds.
//
// Conflict zone (path–velocity decomposition): the route is the polyline p(s) from the robot
// (s = 0) along the global path. A mover at o with constant velocity v occupies route point p(s)
// while |p(s) − (o + v t)| ≤ R, R = robot_radius + mover radius + stand_off, i.e. for t in the
// roots [t1(s), t2(s)] of |v|² t² − 2 (d·v) t + |d|² − R² = 0, d = p(s) − o. Sampled every
// sample_step metres, the zone is s ∈ [s_in, s_out] and t ∈ [T_in, T_out] (the union of the
// windows, clipped to t ≥ 0). A mover whose velocity is within longitudinal_angle of the route's
// direction at the zone (or against it) moves along the route, not across it: kPassSide.
//
// Decision for a crossing mover with T_in ≤ ttc_threshold (later conflicts are ignored, kClear):
//   front feasible  ⇔  t_exit + time_margin ≤ T_in, t_exit the time to walk to s_out at
//                      max_speed from the current speed with acceleration accel_limit;
//   otherwise behind: the robot may reach s_in no earlier than T_out', so its speed is limited to
//     v_cap = min(max_speed, s_in / T_out', √(2 accel_limit s_in))  (arrive as the mover leaves,
//                                                                  and be able to stop there);
//     T_out' is the zone's T_out for the smaller radius R' = robot_radius + mover radius +
//     behind_gap: passing behind someone who walks away needs less room than meeting them (in a
//     2.4 m corridor a pacing pedestrian never leaves the stand-off zone of the corridor's axis);
//   v_cap < creep_speed is reported as kYield (the robot stands at the stand-off and waits);
//   T_out' ≤ 0.05 s (the mover has walked clear of the route): behind at full speed.
// Hysteresis: a mover decided "front" stays "front" while t_exit + time_margin − hysteresis ≤
// T_in; one decided "behind"/"yield" turns "front" only when t_exit + time_margin + hysteresis ≤
// T_in. A robot already inside a zone, i.e. within R of the mover now (robot_inside; not merely a
// zone that starts at s = 0 and is occupied now somewhere further along), goes on behind a
// mover that has walked clear (T_out' ≤ 0.05 s), waits if the mover will pass at least 0.1 m
// clear of its footprint, and otherwise keeps going: standing in a walking lane is the worst
// choice (kPassFront).
#pragma once

#include <algorithm>

#include <Eigen/Core>
#include <map>
#include <vector>

#include "nav/common/result.hpp"

namespace bipednav::planning {

struct PassingConfig {
  double robot_radius = 0.3;          // m, footprint circle
  double stand_off = 0.5;             // m kept between the footprint and the mover's surface
  double behind_gap = 0.2;            // m between them when passing behind a mover walking away
  double social_margin = 0.0;         // m added to a mover's radius for the local planner
  double ttc_threshold = 8.0;         // s; conflicts that begin later are not acted on yet
  double time_margin = 1.0;           // s the robot must have left the zone before the mover enters
  double hysteresis = 0.5;            // s added to / taken from time_margin to change a decision
  double max_speed = 0.5;             // m/s, the robot's cruise speed (TEB max_vel_x)
  double accel_limit = 0.3;           // m/s², the robot's acceleration (TEB acc_lim_x)
  double creep_speed = 0.05;          // m/s; a lower limit means the robot yields (waits)
  double longitudinal_angle = 0.6;    // rad; movers this close to (anti)parallel move along the route
  double sample_step = 0.05;          // m between route samples
  double lookahead = 5.0;             // m of route examined
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const PassingConfig& config);

/// A tracked moving obstacle, world frame.
struct Mover {
  int id = 0;                                          // stable across cycles (the tracker's id)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, centre, now
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
  double radius = 0.0;                                 // m, covering what the sensors saw of it
  double body_radius = 0.0;                            // m, its own (≤ radius: the tracker's fitted circle)
};

/// Where a mover's straight track o + v t, 0 ≤ t ≤ t_max, comes closest to the point p: the time
/// (s; 0 for a mover that stands or walks away from p) and the distance between centre and p (m).
struct TrackApproach {
  double time = 0.0;
  double distance = 0.0;
};
inline TrackApproach ClosestApproach(const Mover& m, const Eigen::Vector2d& p, double t_max) {
  const Eigen::Vector2d d = m.position - p;
  const double vv = m.velocity.squaredNorm();
  const double t = vv > 1e-12 ? std::clamp(-d.dot(m.velocity) / vv, 0.0, t_max) : 0.0;
  return TrackApproach{t, (d + t * m.velocity).norm()};
}

enum class PassingMode {
  kClear,       // no conflict within the route and ttc_threshold
  kPassFront,   // the robot crosses the mover's track first, at full speed
  kPassBehind,  // the robot slows to reach the track after the mover has passed
  kYield,       // the robot stands before the track until the mover has passed
  kPassSide,    // head-on, overtaking, or standing: lateral avoidance by the local planner
};
const char* ToString(PassingMode mode);

/// The conflict of one mover with the route (zone of the header comment).
struct ConflictZone {
  bool exists = false;
  double s_in = 0.0, s_out = 0.0;  // m along the route
  double t_in = 0.0, t_out = 0.0;  // s from now
  // Unit direction of the route across the zone: the chord p(s_in) -> p(s_out), or the tangent
  // at s_in when the zone is shorter than 0.2 m (a short first segment from the robot to the
  // nearest path point points anywhere and must not decide whether a mover is head-on).
  Eigen::Vector2d route_direction = Eigen::Vector2d::UnitX();
  bool robot_inside = false;  // route[0] (the robot) is within the clearance radius now
};

/// The zone of `mover` on `route` (polyline, route[0] = robot) with clearance radius R.
ConflictZone FindConflictZone(const std::vector<Eigen::Vector2d>& route, const Mover& mover, double clearance_radius,
                              double sample_step, double lookahead);

struct MoverDecision {
  int id = 0;
  PassingMode mode = PassingMode::kClear;
  ConflictZone zone;
  double speed_limit = 0.0;  // m/s this mover allows (max_speed unless behind/yield)
};

struct PassingResult {
  double speed_limit = 0.0;  // m/s, the smallest over the movers (max_speed without conflicts)
  bool yielding = false;     // some mover is kYield or kPassBehind: the robot is waiting on a mover
  std::vector<MoverDecision> decisions;  // one per mover, in input order
};

class PassingDecider {
 public:
  static Result<PassingDecider> Create(const PassingConfig& config);

  /// One cycle: the route (route[0] = the robot's position), the robot's speed along it (m/s)
  /// and the movers. Remembers each mover's decision for the hysteresis; forgets movers that
  /// are no longer reported.
  PassingResult Decide(const std::vector<Eigen::Vector2d>& route, double robot_speed, const std::vector<Mover>& movers);
  void Reset() { last_.clear(); }
  const PassingConfig& config() const { return config_; }

 private:
  explicit PassingDecider(const PassingConfig& c) : config_(c) {}
  MoverDecision DecideOne(const std::vector<Eigen::Vector2d>& route, double robot_speed, const Mover& mover) const;
  /// T_out' (header comment): when the mover has left the behind_gap zone of the route (s).
  double BehindExitTime(const std::vector<Eigen::Vector2d>& route, const Mover& mover) const;

  PassingConfig config_;
  std::map<int, PassingMode> last_;  // previous cycle's mode per mover id
};

/// Time (s) to walk `distance` starting at speed v0 towards v_max with acceleration a.
double TimeToTravel(double distance, double v0, double v_max, double a);

}  // namespace bipednav::planning
