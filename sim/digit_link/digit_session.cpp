#include "sim/digit_link/digit_session.hpp"

#include <chrono>
#include <optional>

#include "sim/digit_link/agility_messages.hpp"
#include "sim/digit_link/host_port.hpp"
#include "sim/digit_link/resolve_host.hpp"
#include "sim/digit_link/text_format.hpp"

namespace bipednav::sim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kReaskPeriod = 0.25;  // s between get-privileges / repeated queries

Clock::time_point After(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

double SecondsLeft(Clock::time_point deadline) {
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}

/// Counts malformed frames and keeps the last one for the error message.
struct BadFrames {
  int total = 0;
  int in_a_row = 0;
  std::string last;
  void Add(const std::string& why) { ++total, ++in_a_row, last = why; }
  std::string Note() const {
    if (total == 0) return "";
    return "; received " + std::to_string(total) + " malformed message(s), last: " + last;
  }
};

/// Waits for a message of type `wanted` until `deadline`, re-sending `reask` every 0.25 s.
/// `accept` returns true to finish, false to keep waiting, or sets `fail` to abort.
template <typename Accept>
std::optional<std::string> WaitFor(WsClient& client, const std::string& where, const std::string& reask,
                                   Clock::time_point deadline, int max_bad, BadFrames& bad,
                                   const Accept& accept) {
  auto next_ask = After(kReaskPeriod);
  while (true) {
    const double left = SecondsLeft(deadline);
    if (left <= 0.0) return std::nullopt;  // caller reports the timeout
    std::string frame;
    if (!client.Receive(&frame, std::min(left, 0.05))) {
      if (!client.IsOpen()) return "connection closed during " + where + ": " + client.CloseReason();
      if (Clock::now() >= next_ask) {
        client.Send(reask);
        next_ask = After(kReaskPeriod);
      }
      continue;
    }
    auto msg = agility::ParseMessage(frame);
    if (!msg.ok()) {
      bad.Add(msg.error());
      if (bad.in_a_row >= max_bad) {
        return std::to_string(bad.in_a_row) + " malformed messages in a row during " + where +
               ", last: " + bad.last;
      }
      continue;
    }
    bad.in_a_row = 0;
    if (msg->type == "error") return "the robot answered " + where + " with an error: " + agility::ErrorInfo(*msg);
    std::string fail;
    if (accept(*msg, fail)) return std::string();
    if (!fail.empty()) return fail;
  }
}

}  // namespace

Result<DigitSession> OpenDigitSession(const DigitLinkConfig& config) {
  const std::string where = "Digit at " + HostPort{config.host, static_cast<std::uint16_t>(config.port)}.ToString();
  const auto connect_deadline = After(config.connect_timeout);
  auto address = ResolveHost(config.host, config.connect_timeout);
  if (!address.ok()) return MakeError(where + ": " + address.error());
  WsConnectOptions options;
  options.address = *address;
  options.port = static_cast<std::uint16_t>(config.port);
  options.subprotocol = agility::kSubprotocol;
  options.timeout_s = std::max(SecondsLeft(connect_deadline), 0.05);
  auto connected = WsClient::Connect(options);
  if (!connected.ok()) return MakeError(where + ": " + connected.error());
  DigitSession session;
  session.client = std::shared_ptr<WsClient>(std::move(*connected));
  WsClient& client = *session.client;
  BadFrames bad;

  // 1. The change-action-command privilege.
  client.Send(agility::RequestPrivilege(config.privilege_priority));
  client.Send(agility::GetPrivileges());
  std::optional<bool> last_held;
  const auto privilege_deadline = After(config.privilege_timeout);
  auto granted = WaitFor(client, "the privilege request", agility::GetPrivileges(), privilege_deadline,
                         config.max_consecutive_bad_messages, bad,
                         [&](const agility::Message& m, std::string&) {
                           if (m.type != "privileges") return false;
                           const auto held = agility::PrivilegeHeld(m, agility::kActionPrivilege);
                           if (held.has_value()) last_held = held;
                           return held.value_or(false);
                         });
  if (!granted.has_value()) {
    std::string detail = !last_held.has_value() ? "no privileges reply received"
                                                : "the robot reports it is not held (another client may own it)";
    return MakeError(where + ": privilege '" + std::string(agility::kActionPrivilege) + "' not granted within " +
                     FormatSeconds(config.privilege_timeout) + " (" + detail + ")" + bad.Note());
  }
  if (!granted->empty()) return MakeError(where + ": " + *granted);

  // 2. The first base pose.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  client.Send(agility::GetBaseKinematics());
  const auto pose_deadline = After(config.kinematics_timeout);
  auto answered = WaitFor(client, "the base kinematics query", agility::GetBaseKinematics(), pose_deadline,
                          config.max_consecutive_bad_messages, bad,
                          [&](const agility::Message& m, std::string& fail) {
                            if (m.type != "object-kinematics") return false;
                            auto p = agility::ParseKinematics(m);
                            if (!p.ok()) {
                              fail = "unusable base kinematics reply: " + p.error();
                              return false;
                            }
                            pose = *p;
                            return true;
                          });
  if (!answered.has_value()) {
    return MakeError(where + ": no answer to get-object-kinematics within " +
                     FormatSeconds(config.kinematics_timeout) + bad.Note());
  }
  if (!answered->empty()) return MakeError(where + ": " + *answered);
  session.base_in_world = pose;
  return session;
}

}  // namespace bipednav::sim
