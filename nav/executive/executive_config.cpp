#include "nav/executive/executive_config.hpp"

#include <cmath>

namespace bipednav::nav {
namespace {

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }
bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

Result<void> Validate(const ExecutiveConfig& c) {
  struct Check {
    bool ok;
    const char* message;
  };
  const Check checks[] = {
      {Positive(c.planner_frequency), "planner_frequency must be > 0"},
      {Positive(c.controller_frequency), "controller_frequency must be > 0"},
      {Positive(c.planner_patience), "planner_patience must be > 0"},
      {Positive(c.controller_patience), "controller_patience must be > 0"},
      {Positive(c.xy_goal_tolerance), "xy_goal_tolerance must be > 0"},
      {Positive(c.yaw_goal_tolerance), "yaw_goal_tolerance must be > 0"},
      {Positive(c.rotate_gain), "rotate_gain must be > 0"},
      {Positive(c.max_vel_theta), "max_vel_theta must be > 0"},
      {NonNegative(c.min_rotate_vel) && c.min_rotate_vel <= c.max_vel_theta,
       "min_rotate_vel must be in [0, max_vel_theta]"},
      {NonNegative(c.approach_distance), "approach_distance must be >= 0"},
      {Positive(c.approach_speed), "approach_speed must be > 0"},
      {Positive(c.approach_max_bearing), "approach_max_bearing must be > 0"},
      {NonNegative(c.recovery_stop_duration), "recovery_stop_duration must be >= 0"},
      {Positive(c.recovery_backoff_speed), "recovery_backoff_speed must be > 0"},
      {NonNegative(c.recovery_backoff_max_distance), "recovery_backoff_max_distance must be >= 0"},
      {Positive(c.recovery_backoff_check_distance), "recovery_backoff_check_distance must be > 0"},
      {Positive(c.replan_route_change_distance), "replan_route_change_distance must be > 0"},
  };
  for (const Check& check : checks) {
    if (!check.ok) return MakeError(std::string("ExecutiveConfig: ") + check.message);
  }
  return {};
}

}  // namespace bipednav::nav
