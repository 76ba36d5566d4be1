// Encoding and decoding of the Agility JSON API messages DigitLink uses (DESIGN.md §2).
//
// Wire format: every WebSocket text frame is a JSON array `[type, {fields}]`, optionally followed
// by a reference number (`[type, {fields}, ref]`), which we ignore. Poses use Agility's `rpyxyz`
// layout [roll, pitch, yaw, x, y, z] (radians, metres) with R = Rz(yaw) * Ry(pitch) * Rx(roll);
// `qxyz` = [qw, qx, qy, qz, x, y, z] is accepted as well. Velocities sent in `action-move` are
// body-frame `rpyxyz` = [0, 0, wz, vx, vy, 0] (rad/s, m/s, REP-103: x forward, y left, z up).
//
// Pure functions: no sockets, no threads, no clocks.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "nav/common/pose2d.hpp"
#include "nav/common/result.hpp"

namespace bipednav::sim::agility {

inline constexpr const char* kSubprotocol = "json-v1-agility";
inline constexpr const char* kActionPrivilege = "change-action-command";

/// `["request-privilege", {"privilege": "change-action-command", "priority": priority}]`
std::string RequestPrivilege(int priority = 0);
/// `["get-privileges", {}]`: asks the robot to report which privileges this session holds.
std::string GetPrivileges();
/// `["action-move", {"velocity": {"rpyxyz": [0, 0, wz, vx, vy, 0]}}]`
std::string ActionMove(const Twist2D& body_twist);
/// `["get-object-kinematics", {"object": {"robot-frame": "base"},
///   "relative-to": {"special-frame": "world"}, "in-coordinates-of": {}}]`
std::string GetBaseKinematics();

/// One decoded message: its type and its field object (empty object when absent).
struct Message {
  std::string type;
  std::string fields_json;  // the field object, re-serialised (kept as text: no JSON in the API)
};

/// Decodes a frame; errors describe why it is not an Agility message (bad JSON, not an array,
/// type not a string, fields not an object).
Result<Message> ParseMessage(const std::string& text);

/// From a `privileges` message: whether `privilege` is held. Tolerates the documented shape
/// `{"privileges": [{"privilege": NAME, "has": BOOL, ...}]}` as well as a list of names, a
/// name→bool map and a flat `{"privilege": NAME, "has": BOOL}`. nullopt: the message does not
/// mention the privilege (or cannot be read).
std::optional<bool> PrivilegeHeld(const Message& privileges, const std::string& privilege);

/// From an `object-kinematics` message: the transform as an isometry (world ← base).
Result<Eigen::Isometry3d> ParseKinematics(const Message& kinematics);

/// From an `error` (or `warning`) message: the `info` text, or the whole field object.
std::string ErrorInfo(const Message& error);

/// Pose from Agility's rpyxyz layout (see the file comment).
Eigen::Isometry3d PoseFromRpyXyz(double roll, double pitch, double yaw, double x, double y,
                                 double z);

/// Shortens a frame for an error message (at most `max_chars`, with "..." appended).
std::string Excerpt(const std::string& text, std::size_t max_chars = 80);

}  // namespace bipednav::sim::agility
