// The motion schedule of a scenario obstacle: its state as a pure function of sim time
// (docs/scenario-format.md, `motion`). Deterministic and exact up to floating-point rounding;
// the world builder moves mocap bodies with it, tests and metrics use it as ground truth.
//
// Schedule of a dynamic obstacle with waypoints w0..w(n-1), speed v, start time t0:
//   t < t0: rests at w0. From t0 it moves along the polyline at constant speed v, so the arc
//   length travelled is s = v (t - t0):
//   - once:     w0 -> ... -> w(n-1), then rests at w(n-1) forever;
//   - loop:     w0 -> ... -> w(n-1) -> w0 (closing segment), repeating with period L_closed / v;
//   - pingpong: w0 -> ... -> w(n-1) -> ... -> w0, repeating with period 2 L / v.
//   At a waypoint the state is the one of the segment that starts there (right-continuous), e.g.
//   a pingpong obstacle exactly at w(n-1) already moves back. Zero-length segments take no time.
//   A single waypoint (or a polyline of zero length) means the obstacle never moves.
// A static obstacle rests at its `xy`. The yaw is the obstacle's constant `yaw` (boxes do not
// turn along their path). `present` is appear <= t < vanish; the position and velocity are those
// of the schedule whether or not the obstacle is present.
#pragma once

#include "sim/scenario/scenario.hpp"

namespace bipednav::sim {

struct ObstacleState {
  bool present = false;  // appear <= t < vanish
  double x = 0.0;        // m, world frame
  double y = 0.0;        // m
  double yaw = 0.0;      // rad
  double vx = 0.0;       // m/s, world frame
  double vy = 0.0;       // m/s
};

/// The obstacle's state at sim time `t` (s); any t, including t < 0 (rests at the start).
ObstacleState StateAt(const Obstacle& obstacle, double t);

}  // namespace bipednav::sim
