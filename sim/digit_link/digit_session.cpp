#include "sim/digit_link/digit_session.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "sim/digit_link/agility_messages.hpp"
#include "sim/digit_link/host_port.hpp"
#include "sim/digit_link/resolve_host.hpp"
#include "sim/digit_link/text_format.hpp"

namespace bipednav::sim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kReaskPeriod = 0.25;  // s between repeated kinematics queries
constexpr double kPollPeriod = 0.05;   // s: longest wait for a frame (the stop flag is checked between)

Clock::time_point After(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

double SecondsLeft(Clock::time_point deadline) {
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}

bool Stopped(const std::atomic<bool>* stop) { return stop != nullptr && stop->load(); }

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

/// One handshake step: waits for the message `accept` takes until `deadline`, calling `reask`
/// every kReaskPeriod when given. `accept` returns true to finish, false to keep waiting, or sets
/// `fail`. Errors are attributed through the session's ledger: one about an essential request
/// fails the step, any other becomes a warning.
class Step {
 public:
  Step(DigitSession& session, const DigitLinkConfig& config, const std::atomic<bool>* stop, std::string what)
      : session_(session), config_(config), stop_(stop), what_(std::move(what)) {}

  /// nullopt: the deadline passed; "" done; otherwise why the session fails.
  template <typename Accept, typename Reask>
  std::optional<std::string> Run(Clock::time_point deadline, const Accept& accept, const Reask& reask) {
    WsClient& client = *session_.client;
    auto next_ask = After(kReaskPeriod);
    while (true) {
      if (Stopped(stop_)) return "stopped during " + what_;
      const double left = SecondsLeft(deadline);
      if (left <= 0.0) return std::nullopt;
      std::string frame;
      if (!client.Receive(&frame, std::min(left, kPollPeriod))) {
        if (!client.IsOpen()) return "connection closed during " + what_ + ": " + client.CloseReason();
        if (Clock::now() >= next_ask) {
          reask();
          next_ask = After(kReaskPeriod);
        }
        continue;
      }
      auto msg = agility::ParseMessage(frame);
      if (!msg.ok()) {
        bad_.Add(msg.error());
        if (bad_.in_a_row >= config_.max_consecutive_bad_messages) {
          return std::to_string(bad_.in_a_row) + " malformed messages in a row during " + what_ + ", last: " +
                 bad_.last;
        }
        continue;
      }
      bad_.in_a_row = 0;
      if (msg->type == "error") {
        const RequestKind kind = msg->ref ? session_.ledger.Lookup(*msg->ref) : RequestKind::kUnknown;
        const std::string info = agility::ErrorInfo(*msg);
        if (IsEssential(kind)) return std::string("the robot refused ") + ToString(kind) + ": " + info;
        session_.warnings.push_back(kind != RequestKind::kUnknown ? std::string("error about ") + ToString(kind) + ": " + info
                                                                  : "error not tied to a request of ours: " + info);
        continue;
      }
      std::string fail;
      if (accept(*msg, fail)) return std::string();
      if (!fail.empty()) return fail;
    }
  }

  std::string Notes() const {
    std::string notes = bad_.Note();
    if (!session_.warnings.empty()) notes += "; the robot reported: " + session_.warnings.back();
    return notes;
  }

 private:
  DigitSession& session_;
  const DigitLinkConfig& config_;
  const std::atomic<bool>* stop_;
  std::string what_;
  BadFrames bad_;
};

}  // namespace

Result<DigitSession> OpenDigitSession(const DigitLinkConfig& config, const std::atomic<bool>* stop) {
  const std::string where = "Digit at " + HostPort{config.host, static_cast<std::uint16_t>(config.port)}.ToString();
  const auto connect_deadline = After(config.connect_timeout);
  auto address = ResolveHost(config.host, config.connect_timeout, stop);
  if (!address.ok()) return MakeError(where + ": " + address.error());
  WsConnectOptions options;
  options.address = *address;
  options.port = static_cast<std::uint16_t>(config.port);
  options.subprotocol = agility::kSubprotocol;
  options.timeout_s = std::max(SecondsLeft(connect_deadline), 0.05);
  options.stop = stop;
  auto connected = WsClient::Connect(options);
  if (!connected.ok()) return MakeError(where + ": " + connected.error());
  DigitSession session;
  session.client = std::shared_ptr<WsClient>(std::move(*connected));
  WsClient& client = *session.client;

  // 1. The change-action-command privilege: asked once; the robot answers with `privileges`.
  client.Send(agility::RequestPrivilege(config.privilege_priority, session.ledger.Issue(RequestKind::kPrivilege)));
  std::optional<bool> last_held;
  Step privilege(session, config, stop, "the privilege request");
  auto granted = privilege.Run(
      After(config.privilege_timeout),
      [&](const agility::Message& m, std::string&) {
        if (m.type != "privileges") return false;
        const auto held = agility::PrivilegeHeld(m, agility::kActionPrivilege);
        if (held.has_value()) last_held = held;
        return held.value_or(false);
      },
      [] {});
  if (!granted.has_value()) {
    std::string detail = !last_held.has_value() ? "no privileges reply received"
                                                : "the robot reports it is not held (another client may own it)";
    return MakeError(where + ": privilege '" + std::string(agility::kActionPrivilege) + "' not granted within " +
                     FormatSeconds(config.privilege_timeout) + " (" + detail + ")" + privilege.Notes());
  }
  if (!granted->empty()) return MakeError(where + ": " + *granted);

  // 2. The first base pose.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const auto query = [&] { client.Send(agility::GetBaseKinematics(session.ledger.Issue(RequestKind::kKinematics))); };
  query();
  Step first_pose(session, config, stop, "the base kinematics query");
  auto answered = first_pose.Run(
      After(config.first_pose_timeout),
      [&](const agility::Message& m, std::string& fail) {
        if (m.type == "privileges" && agility::PrivilegeHeld(m, agility::kActionPrivilege) == false) {
          fail = "the robot withdrew the '" + std::string(agility::kActionPrivilege) + "' privilege";
          return false;
        }
        if (m.type != "object-kinematics") return false;
        auto p = agility::ParseKinematics(m);
        if (!p.ok()) {
          fail = "unusable base kinematics reply: " + p.error();
          return false;
        }
        pose = *p;
        return true;
      },
      query);
  if (!answered.has_value()) {
    return MakeError(where + ": no answer to get-object-kinematics within " +
                     FormatSeconds(config.first_pose_timeout) + first_pose.Notes());
  }
  if (!answered->empty()) return MakeError(where + ": " + *answered);
  session.base_in_world = pose;
  return session;
}

}  // namespace bipednav::sim
