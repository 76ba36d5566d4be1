// Opening one session with the robot's JSON API: resolve the host, connect with subprotocol
// `json-v1-agility`, request `change-action-command` and wait until it is granted (re-asking with
// `get-privileges` every 0.25 s), then read the base pose once. Used by DigitLink::Create() and by
// every reconnection attempt. Blocks for at most connect_timeout + privilege_timeout +
// kinematics_timeout (wall clock).
#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "nav/common/result.hpp"
#include "sim/digit_link/digit_link_config.hpp"
#include "sim/digit_link/ws_client.hpp"

namespace bipednav::sim {

struct DigitSession {
  std::shared_ptr<WsClient> client;                                // open, privilege held
  Eigen::Isometry3d base_in_world = Eigen::Isometry3d::Identity();  // first reported pose
};

/// `config` must have passed ValidateDigitLinkConfig(). Errors name host:port and the step that
/// failed (resolve, connect, subprotocol, privilege, first pose).
Result<DigitSession> OpenDigitSession(const DigitLinkConfig& config);

}  // namespace bipednav::sim
