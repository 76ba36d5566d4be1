// Opening one session with the robot's JSON API: resolve the host, connect with subprotocol
// `json-v1-agility`, send `request-privilege` for `change-action-command` once and wait until a
// `privileges` message reports it held, then read the base pose once (re-asking
// `get-object-kinematics` every 0.25 s). Used by DigitLink::Create() and by every reconnection
// attempt. Blocks for at most connect_timeout + privilege_timeout + first_pose_timeout (wall
// clock), less when `stop` becomes true (checked every 50 ms).
//
// Errors are attributed by reference number (request_ledger.hpp): an `error` about the privilege
// request fails the session at once; an error about a kinematics query or about no request of
// ours is a warning (kept in DigitSession::warnings, and quoted if the session then times out).
#pragma once

#include <Eigen/Geometry>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/digit_link/digit_link_config.hpp"
#include "sim/digit_link/request_ledger.hpp"
#include "sim/digit_link/ws_client.hpp"

namespace bipednav::sim {

struct DigitSession {
  std::shared_ptr<WsClient> client;                                // open, privilege held
  Eigen::Isometry3d base_in_world = Eigen::Isometry3d::Identity();  // first reported pose
  RequestLedger ledger;                                            // the requests sent so far
  std::vector<std::string> warnings;                               // errors that were not fatal
};

/// `config` must have passed Validate(const DigitLinkConfig&). Errors name host:port and the step that
/// failed (resolve, connect, subprotocol, privilege, first pose, or "stopped").
Result<DigitSession> OpenDigitSession(const DigitLinkConfig& config, const std::atomic<bool>* stop = nullptr);

}  // namespace bipednav::sim
