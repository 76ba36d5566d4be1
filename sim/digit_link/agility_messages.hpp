// Encoding and decoding of the Agility JSON API messages DigitLink uses (docs/architecture.md).
//
// Wire format: every WebSocket text frame is a JSON array `[type, {fields}]`, optionally followed
// by a reference number (`[type, {fields}, ref]`): every request we send carries one, and a reply
// or error that carries one is matched to its request (request_ledger.hpp). Poses use Agility's `rpyxyz`
// layout [roll, pitch, yaw, x, y, z] (radians, metres) with R = Rz(yaw) * Ry(pitch) * Rx(roll);
// `qxyz` = [qw, qx, qy, qz, x, y, z] is accepted as well. Velocities sent in `action-move` are
// body-frame `rpyxyz` = [0, 0, wz, vx, vy, 0] (rad/s, m/s, REP-103: x forward, y left, z up).
//
// Only messages the link needs are sent: request-privilege, action-move, get-object-kinematics
// (docs/digit_link.md says which of them and of the replies we could check against public
// documentation). Incoming frames are bounded before they are parsed: at most kMaxFrameBytes,
// JSON nested at most kMaxNesting deep (a deeper frame is malformed, never parsed or recursed
// into).
//
// Pure functions: no sockets, no threads, no clocks.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"

namespace bipednav::sim::agility {

inline constexpr const char* kSubprotocol = "json-v1-agility";
inline constexpr const char* kActionPrivilege = "change-action-command";

inline constexpr std::size_t kMaxFrameBytes = 1u << 20;  // a longer frame is malformed
inline constexpr int kMaxNesting = 32;                   // arrays/objects; deeper is malformed
inline constexpr double kMaxPoseCoordinate = 1e4;        // m; a farther reported pose is malformed

/// `["request-privilege", {"privilege": "change-action-command", "priority": priority}, ref]`
std::string RequestPrivilege(int priority, std::int64_t ref);
/// `["action-move", {"velocity": {"rpyxyz": [0, 0, wz, vx, vy, 0]}}, ref]`
std::string ActionMove(const Twist2D& body_twist, std::int64_t ref);
/// `["get-object-kinematics", {"object": {"robot-frame": "base"},
///   "relative-to": {"special-frame": "world"}, "in-coordinates-of": {}}, ref]`
std::string GetBaseKinematics(std::int64_t ref);

/// One decoded message: its type, its field object (empty object when absent) and its
/// reference number, if it has an integer one.
struct Message {
  std::string type;
  std::string fields_json;  // the field object, re-serialised (kept as text: no JSON in the API)
  std::optional<std::int64_t> ref;
};

/// Decodes a frame; errors describe why it is not an Agility message (too long, nested too deep,
/// bad JSON, not an array, type not a string, fields not an object).
Result<Message> ParseMessage(const std::string& text);

/// From a `privileges` message: whether `privilege` is held. Tolerates the documented shape
/// `{"privileges": [{"privilege": NAME, "has": BOOL, ...}]}` as well as a list of names, a
/// name→bool map and a flat `{"privilege": NAME, "has": BOOL}`. nullopt: the message does not
/// mention the privilege (or cannot be read).
std::optional<bool> PrivilegeHeld(const Message& privileges, const std::string& privilege);

/// From an `object-kinematics` message: the transform as an isometry (world ← base); refused when
/// a coordinate exceeds kMaxPoseCoordinate or a quaternion is not of unit length (within 1 %).
Result<Eigen::Isometry3d> ParseKinematics(const Message& kinematics);

/// From an `error` (or `warning`) message: the `info` text, or the whole field object (at most
/// 200 characters).
std::string ErrorInfo(const Message& error);

/// Pose from Agility's rpyxyz layout (see the file comment).
Eigen::Isometry3d PoseFromRpyXyz(double roll, double pitch, double yaw, double x, double y,
                                 double z);

/// Shortens a frame for an error message (at most `max_chars`, with "..." appended; control
/// characters escaped).
std::string Excerpt(const std::string& text, std::size_t max_chars = 80);

}  // namespace bipednav::sim::agility
