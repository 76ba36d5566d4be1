#include "sim/digit_link/digit_link_config.hpp"

#include <cmath>

#include "sim/digit_link/host_port.hpp"

namespace bipednav::sim {
namespace {

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }
bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

Result<void> Validate(const DigitLinkConfig& c) {
  auto bad = [](const std::string& field, auto value, const std::string& want) {
    return MakeError("DigitLinkConfig." + field + " = " + std::to_string(value) + ": " + want);
  };
  if (!IsValidHost(c.host)) {
    return MakeError("DigitLinkConfig.host = '" + c.host +
                     "': not a valid host name, IPv4 or IPv6 address");
  }
  if (c.port < 1 || c.port > 65535) return bad("port", c.port, "must be in 1..65535");
  if (!Positive(c.connect_timeout)) return bad("connect_timeout", c.connect_timeout, "must be > 0 s");
  if (!Positive(c.privilege_timeout)) return bad("privilege_timeout", c.privilege_timeout, "must be > 0 s");
  if (!Positive(c.first_pose_timeout)) return bad("first_pose_timeout", c.first_pose_timeout, "must be > 0 s");
  if (!Positive(c.command_rate)) return bad("command_rate", c.command_rate, "must be > 0 Hz");
  if (!Positive(c.kinematics_rate)) return bad("kinematics_rate", c.kinematics_rate, "must be > 0 Hz");
  if (!Positive(c.watchdog_timeout)) return bad("watchdog_timeout", c.watchdog_timeout, "must be > 0 s");
  if (!Positive(c.robot_watchdog_timeout)) {
    return bad("robot_watchdog_timeout", c.robot_watchdog_timeout, "must be > 0 s");
  }
  if (2.0 / c.kinematics_rate > c.robot_watchdog_timeout) {
    return bad("robot_watchdog_timeout", c.robot_watchdog_timeout,
               "must be at least two query periods 2/kinematics_rate (one lost reply must not end the run)");
  }
  if (!NonNegative(c.max_vel_x)) return bad("max_vel_x", c.max_vel_x, "must be >= 0 m/s");
  if (!NonNegative(c.max_vel_x_backwards)) return bad("max_vel_x_backwards", c.max_vel_x_backwards, "must be >= 0 m/s");
  if (!NonNegative(c.max_vel_y)) return bad("max_vel_y", c.max_vel_y, "must be >= 0 m/s");
  if (!NonNegative(c.max_vel_theta)) return bad("max_vel_theta", c.max_vel_theta, "must be >= 0 rad/s");
  if (c.max_consecutive_bad_messages < 1) {
    return bad("max_consecutive_bad_messages", c.max_consecutive_bad_messages, "must be >= 1");
  }
  if (c.reconnect) {
    if (!Positive(c.reconnect_initial_backoff)) {
      return bad("reconnect_initial_backoff", c.reconnect_initial_backoff, "must be > 0 s");
    }
    if (!(c.reconnect_max_backoff >= c.reconnect_initial_backoff) || !std::isfinite(c.reconnect_max_backoff)) {
      return bad("reconnect_max_backoff", c.reconnect_max_backoff, "must be >= reconnect_initial_backoff");
    }
    if (c.reconnect_max_attempts < 1) return bad("reconnect_max_attempts", c.reconnect_max_attempts, "must be >= 1");
  }
  return {};
}

Result<DigitLinkConfig> DigitLinkConfigForHost(const std::string& host_port, DigitLinkConfig base) {
  const auto default_port = static_cast<std::uint16_t>(base.port >= 1 && base.port <= 65535 ? base.port : 8080);
  auto hp = ParseHostPort(host_port, default_port);
  if (!hp.ok()) return MakeError(hp.error());
  base.host = hp->host;
  base.port = hp->port;
  if (Result<void> valid = Validate(base); !valid) return MakeError(valid.error());
  return base;
}

}  // namespace bipednav::sim
