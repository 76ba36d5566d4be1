// Keeping to one side of a head-on pedestrian. TEB left alone with a mover walking down the
// robot's line slows, turns towards one side, then the other, and stops in the mover's way (the
// homotopy choice flips while the mover is nearly on the line). A person commits early to a side
// and walks there. This shifts the route TEB follows sideways past the nearest head-on mover, on
// a side chosen once per mover (hysteresis), so that the band's via-points lead around it.
// World (odometry) frame; metres.
//
// A mover is head-on when its speed is at least min_speed and its velocity points against the
// route within head_on_angle (v·t ≤ −|v| cos(head_on_angle), t the route's unit tangent at the
// mover's projection). With the mover projected onto the route at arc length s_m (ahead of
// the robot, s_m ≥ min_ahead) and signed lateral offset e (left of the route positive), the
// robot must pass at lateral position y* with |y* − e| ≥ needed = robot_radius + mover radius +
// clearance. If |e| ≥ needed nothing is shifted. Otherwise the side is the one kept from earlier
// cycles, else the side away from the mover (e > 0: right, e < 0: left; |e| < 0.05 m: right,
// the walking convention), and y* = e ∓ needed. The route is shifted by y* w(s) along its left
// normal, w(s) = min(1, s/ramp) up to s_m + beyond, then falling back to 0 over ramp. A side
// whose shifted points (sampled every 0.25 m up to s_m + beyond) are not all free
// (`is_free`) is given up for the other. With neither free (a doorway, a narrowing between the
// robot and the mover) the robot steps aside before the narrow part and waits: on the first side
// whose shifted points are free up to end = s_block − wait_back_off (s_block the first blocked
// sample, end ≥ min_wait_distance), the route is shifted with the ramp min(ramp, end) and ends
// at end (wait = true), so TEB's local goal is the waiting spot. Otherwise nothing is shifted.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <vector>

#include "nav/common/result.hpp"
#include "nav/planning/passing/passing_decision.hpp"

namespace bipednav::planning {

struct HeadOnOffsetConfig {
  double robot_radius = 0.3;   // m
  double clearance = 0.25;     // m between footprint and mover surface when they meet
  double head_on_angle = 0.6;  // rad; a velocity this close to against the route is head-on
  double min_speed = 0.15;     // m/s; slower movers are left to the costmap
  double min_ahead = 0.3;      // m; a mover projected closer (or behind) has been met
  double ramp = 1.0;           // m over which the shift grows (and shrinks after the mover)
  double beyond = 1.0;         // m past the mover's projection kept at the full shift
  double wait_back_off = 0.5;  // m between the waiting spot and the first blocked route sample
  double min_wait_distance = 0.5;  // m; a waiting spot closer along the route is not used
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const HeadOnOffsetConfig& config);

enum class PassSide { kNone, kLeft, kRight };
const char* ToString(PassSide side);

struct HeadOnShift {
  int mover_id = -1;           // the mover passed, −1 if none
  PassSide side = PassSide::kNone;
  double lateral = 0.0;        // m, y* (left positive)
  bool wait = false;           // the route ends at a waiting spot beside it (no room to pass)
  double mover_s = 0.0;        // m, s_m
  std::vector<Eigen::Vector2d> route;  // the shifted route (the input when nothing is shifted)
};

class HeadOnOffset {
 public:
  static Result<HeadOnOffset> Create(const HeadOnOffsetConfig& config);

  /// One cycle: the route (route[0] = robot), the movers and a free-space test for a robot
  /// centre. Remembers the side per mover id; forgets movers no longer head-on ahead.
  HeadOnShift Shift(const std::vector<Eigen::Vector2d>& route, const std::vector<Mover>& movers,
                    const std::function<bool(const Eigen::Vector2d&)>& is_free);
  void Reset() { sides_.clear(); }

 private:
  explicit HeadOnOffset(const HeadOnOffsetConfig& c) : config_(c) {}
  HeadOnOffsetConfig config_;
  std::map<int, PassSide> sides_;
};

/// Projection of `point` onto the polyline: arc length, signed lateral offset (left positive)
/// and the unit tangent there.
struct RouteProjection {
  double s = 0.0;
  double lateral = 0.0;
  Eigen::Vector2d tangent = Eigen::Vector2d::UnitX();
};
RouteProjection ProjectOntoRoute(const std::vector<Eigen::Vector2d>& route, const Eigen::Vector2d& point);

}  // namespace bipednav::planning
