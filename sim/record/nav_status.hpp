// bipednav.NavStatus (schema in message_schemas.cpp): the navigator's state at one instant for
// Foxglove's plots — executive state, commanded vs measured body velocity, clearance,
// localisation error, distance to the goal and per-stage compute time. Units: m, m/s, rad/s,
// ms; sim time in s. Distances that are infinite (nothing in range) are written as kFarM.
#pragma once

#include <map>
#include <string>

#include "nav/common/pose2d.hpp"

namespace bipednav::sim::record {

inline constexpr double kFarM = 1000.0;  // stands for "nothing in range" (JSON has no infinity)

struct NavStatus {
  double stamp = 0.0;
  std::string state;           // nav::ToString(ExecutiveState)
  std::string recovery_phase;  // nav::ToString(RecoveryPhase)
  int goal_index = -1;
  Twist2D command;   // body frame
  Twist2D measured;  // body (heading) frame: the proprioceptive odometry reading
  double clearance_m = 0.0;
  double min_clearance_m = 0.0;
  double localization_error_m = 0.0;
  double goal_distance_m = 0.0;
  std::map<std::string, double> timing_ms;  // stage -> ms since the previous status
};

std::string NavStatusJson(const NavStatus& status);

}  // namespace bipednav::sim::record
