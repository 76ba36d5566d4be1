// Configuration of DigitLink, the Agility JSON API client behind the walking-controller
// interface. All durations are wall-clock seconds (the robot is real), rates in Hz, velocities in
// the body frame (m/s, rad/s). Defaults suit a Digit on the robot's own network (10.10.1.1) or
// Agility's simulator on 127.0.0.1.
#pragma once

#include <string>

#include "nav/common/result.hpp"

namespace bipednav::sim {

struct DigitLinkConfig {
  std::string host = "127.0.0.1";  // DNS name, IPv4 or IPv6 address (no brackets, no port)
  int port = 8080;                 // Agility's JSON API port

  double connect_timeout = 3.0;     // DNS + TCP connect + WebSocket handshake
  double privilege_timeout = 3.0;   // request-privilege until `change-action-command` is granted
  double first_pose_timeout = 1.0;  // the wait for the first kinematics reply in Create()
  int privilege_priority = 0;       // `priority` of request-privilege

  double command_rate = 20.0;      // action-move re-send rate; a new command goes out at once
  double kinematics_rate = 20.0;   // get-object-kinematics query rate
  double watchdog_timeout = 0.2;   // navigator side: no SetVelocityCommand() for this long -> zero
                                   // velocity until a new command arrives
  double robot_watchdog_timeout = 0.2;  // robot side: no kinematics reply for this long -> zero
                                        // velocity at once and the link fails (ends the run)

  // Safety clamp on every command (names as teb_local_planner).
  double max_vel_x = 1.0;            // forward
  double max_vel_x_backwards = 0.5;  // magnitude of the largest backward speed
  double max_vel_y = 0.3;            // lateral, either side
  double max_vel_theta = 1.0;        // yaw rate, either sense

  int max_consecutive_bad_messages = 5; // malformed frames in a row before the link gives up

  bool reconnect = false;                  // re-connect after a lost connection
  double reconnect_initial_backoff = 0.25; // first wait; doubles after every failed attempt
  double reconnect_max_backoff = 4.0;      // cap of the wait
  int reconnect_max_attempts = 5;          // failed attempts before the link gives up
};

/// Ok, or what is wrong with the config (names the field and the bad value).
Result<void> Validate(const DigitLinkConfig& config);

/// `base` with host and port taken from a `--digit-host HOST[:PORT]` argument (port defaults to
/// base.port), validated; errors quote the argument (the caller names the option).
Result<DigitLinkConfig> DigitLinkConfigForHost(const std::string& host_port, DigitLinkConfig base = {});

}  // namespace bipednav::sim
