#include "sim/digit_link/digit_link.hpp"

#include <algorithm>
#include <cmath>

#include "sim/digit_link/agility_messages.hpp"
#include "sim/digit_link/digit_session.hpp"
#include "sim/digit_link/host_port.hpp"
#include "sim/digit_link/text_format.hpp"
#include "sim/digit_link/ws_client.hpp"

namespace bipednav::sim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTick = 0.005;  // s: longest wait of the background loop for a frame

Clock::duration Seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

double Yaw(const Eigen::Isometry3d& pose) { return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)); }

bool IsZero(const Twist2D& t) { return t.vx == 0.0 && t.vy == 0.0 && t.wz == 0.0; }

}  // namespace

Result<std::unique_ptr<DigitLink>> DigitLink::Create(const DigitLinkConfig& config, const std::atomic<bool>* stop) {
  const Result<void> valid = Validate(config);
  if (!valid.ok()) return MakeError(valid.error());
  auto session = OpenDigitSession(config, stop);
  if (!session.ok()) return MakeError(session.error());
  std::unique_ptr<DigitLink> link(new DigitLink(config, std::move(*session)));
  link->worker_ = std::thread([raw = link.get()] { raw->Run(); });
  return link;
}

DigitLink::DigitLink(const DigitLinkConfig& config, DigitSession session)
    : config_(config), client_(std::move(session.client)), ledger_(session.ledger), pose_(session.base_in_world) {
  pose_seq_ = 1;
  last_pose_wall_ = Clock::now();
  last_diff_pose_ = pose_;
  last_diff_wall_ = last_pose_wall_;
  stats_.connected = true;
  if (!session.warnings.empty()) stats_.last_warning = Where() + " reported during the handshake: " + session.warnings.back();
}

DigitLink::~DigitLink() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    shutdown_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

std::string DigitLink::Where() const {
  return "Digit at " + HostPort{config_.host, static_cast<std::uint16_t>(config_.port)}.ToString();
}

Twist2D DigitLink::Clamp(const Twist2D& c) const {
  if (!std::isfinite(c.vx) || !std::isfinite(c.vy) || !std::isfinite(c.wz)) return Twist2D{};
  Twist2D out;
  out.vx = std::clamp(c.vx, -config_.max_vel_x_backwards, config_.max_vel_x);
  out.vy = std::clamp(c.vy, -config_.max_vel_y, config_.max_vel_y);
  out.wz = std::clamp(c.wz, -config_.max_vel_theta, config_.max_vel_theta);
  return out;
}

void DigitLink::SetVelocityCommand(const Twist2D& command, double /*now*/) {
  const Twist2D clamped = Clamp(command);
  std::lock_guard<std::mutex> lock(mu_);
  if (!std::isfinite(command.vx) || !std::isfinite(command.vy) || !std::isfinite(command.wz)) {
    stats_.last_warning = "non-finite velocity command replaced by zero";
  }
  command_ = clamped;
  command_wall_ = Clock::now();
  have_command_ = true;
  command_pending_ = true;
}

void DigitLink::Stop(double /*now*/) {
  std::shared_ptr<WsClient> client;
  {
    std::lock_guard<std::mutex> lock(mu_);
    command_ = Twist2D{};
    command_wall_ = Clock::now();
    have_command_ = true;
    command_pending_ = true;
    client = client_;
  }
  if (client) SendMove(*client, Twist2D{});
}

ControllerStatus DigitLink::Update(double now) {
  std::lock_guard<std::mutex> lock(mu_);
  if (pose_seq_ != stamped_seq_) {
    stamped_seq_ = pose_seq_;
    stamp_ = now;
  }
  if (failed_) return ControllerStatus{false, failure_};
  return ControllerStatus{};
}

BaseState DigitLink::State() const {
  std::lock_guard<std::mutex> lock(mu_);
  return BaseState{stamp_, pose_, velocity_};
}

DigitLinkStats DigitLink::Stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return stats_;
}

std::shared_ptr<WsClient> DigitLink::CurrentClient() const {
  std::lock_guard<std::mutex> lock(mu_);
  return client_;
}

void DigitLink::Fail(const std::string& message) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!failed_) failure_ = message;
  failed_ = true;
  stats_.connected = false;
}

void DigitLink::SendMove(WsClient& client, const Twist2D& command) {
  std::int64_t ref = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    ref = ledger_.Issue(RequestKind::kMotion);
  }
  if (!client.Send(agility::ActionMove(command, ref))) return;
  std::lock_guard<std::mutex> lock(mu_);
  ++stats_.commands_sent;
  if (IsZero(command)) ++stats_.zero_commands_sent;
}

void DigitLink::SendQuery(WsClient& client) {
  std::int64_t ref = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    ref = ledger_.Issue(RequestKind::kKinematics);
  }
  client.Send(agility::GetBaseKinematics(ref));
}

void DigitLink::OnError(const agility::Message& error) {
  ++stats_.error_replies;
  const RequestKind kind = error.ref ? ledger_.Lookup(*error.ref) : RequestKind::kUnknown;
  const std::string info = agility::ErrorInfo(error);
  if (IsEssential(kind)) {
    if (!failed_) failure_ = Where() + " refused " + ToString(kind) + ": " + info;
    failed_ = true;
    return;
  }
  stats_.last_warning = Where() + (kind != RequestKind::kUnknown
                                       ? std::string(" answered ") + ToString(kind) + " with an error: "
                                       : std::string(" reported an error not tied to a request of ours: ")) + info;
}

void DigitLink::OnPose(const Eigen::Isometry3d& pose, Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mu_);
  pose_ = pose;
  ++pose_seq_;
  ++stats_.kinematics_replies;
  last_pose_wall_ = now;
  const double dt = std::chrono::duration<double>(now - last_diff_wall_).count();
  if (dt >= 0.02) {  // finite difference over >= 20 ms to keep arrival jitter small
    const Eigen::Vector3d dp = pose.translation() - last_diff_pose_.translation();
    const double yaw0 = Yaw(last_diff_pose_);
    const double c = std::cos(yaw0);
    const double s = std::sin(yaw0);
    velocity_.vx = (c * dp.x() + s * dp.y()) / dt;
    velocity_.vy = (-s * dp.x() + c * dp.y()) / dt;
    velocity_.wz = AngleDiff(Yaw(pose), yaw0) / dt;
    last_diff_pose_ = pose;
    last_diff_wall_ = now;
  }
}

void DigitLink::HandleFrame(const std::string& frame, Clock::time_point now) {
  auto msg = agility::ParseMessage(frame);
  std::string bad;
  bool used = false;  // a kinematics reply that answers one of our queries (or names none)
  if (msg.ok() && msg->type == "object-kinematics") {
    RequestKind kind = RequestKind::kKinematics;
    if (msg->ref) {
      std::lock_guard<std::mutex> lock(mu_);
      kind = ledger_.Lookup(*msg->ref);
    }
    auto pose = agility::ParseKinematics(*msg);
    if (!pose.ok()) {
      bad = pose.error();
    } else if (kind == RequestKind::kKinematics) {
      OnPose(*pose, now);
      used = true;
    }
  } else if (!msg.ok()) {
    bad = msg.error();
  }
  std::lock_guard<std::mutex> lock(mu_);
  if (!bad.empty()) {
    ++stats_.malformed_messages;
    stats_.last_warning = "malformed message from " + Where() + ": " + bad;
    if (++bad_in_a_row_ >= config_.max_consecutive_bad_messages && !failed_) {
      failed_ = true;
      failure_ = Where() + " sent " + std::to_string(bad_in_a_row_) + " malformed messages in a row, last: " + bad;
    }
    return;
  }
  bad_in_a_row_ = 0;
  const std::string& type = msg->type;
  if (type == "object-kinematics") {
    if (!used) ++stats_.unexpected_messages;
    return;
  }
  if (type == "error") {
    OnError(*msg);
  } else if (type == "privileges") {
    const auto held = agility::PrivilegeHeld(*msg, agility::kActionPrivilege);
    if (held.has_value() && !*held && !failed_) {
      failed_ = true;
      failure_ = Where() + " revoked the '" + std::string(agility::kActionPrivilege) +
                 "' privilege (another client may have taken control)";
    }
  } else if (type == "warning") {
    stats_.last_warning = Where() + " warning: " + agility::ErrorInfo(*msg);
  } else {
    ++stats_.unexpected_messages;
  }
}

void DigitLink::Run() {
  try {
    Loop();
  } catch (const std::exception& e) {
    Fail(Where() + ": internal error in the link: " + e.what());
  }
  // Leaving (shutdown, failure, exception): stop the robot if the socket still allows it.
  std::shared_ptr<WsClient> client = CurrentClient();
  if (client->IsOpen()) SendMove(*client, Twist2D{});
  client->Close();
  std::lock_guard<std::mutex> lock(mu_);
  stats_.connected = false;
}

void DigitLink::Loop() {
  auto next_command = Clock::now();
  auto next_query = Clock::now();
  bool was_fresh = false;
  std::shared_ptr<WsClient> client = CurrentClient();
  while (!shutdown_) {
    if (!client->IsOpen()) {
      std::string frame;  // drain what arrived before the close
      Clock::time_point arrived;
      while (client->Receive(&frame, 0.0, &arrived)) HandleFrame(frame, arrived);
      if (!Reconnect(client->CloseReason())) return;
      client = CurrentClient();
      SendMove(*client, Twist2D{});  // a new session starts standing still
      next_command = next_query = Clock::now();
      continue;
    }
    // Everything that has arrived, stamped with its arrival: the robot-side watchdog judges the
    // robot, not how promptly this thread was scheduled.
    std::string frame;
    Clock::time_point arrived;
    if (client->Receive(&frame, kTick, &arrived)) {
      do {
        HandleFrame(frame, arrived);
      } while (client->Receive(&frame, 0.0, &arrived));
    }
    const auto now = Clock::now();

    Twist2D command;
    bool pending = false;
    bool fresh = false;
    bool failed = false;
    double silence = 0.0;
    {
      std::lock_guard<std::mutex> lock(mu_);
      fresh = have_command_ && now - command_wall_ < Seconds(config_.watchdog_timeout);
      command = fresh ? command_ : Twist2D{};
      pending = command_pending_;
      command_pending_ = false;
      if (was_fresh && !fresh) ++stats_.watchdog_trips;
      failed = failed_;
      silence = std::chrono::duration<double>(now - last_pose_wall_).count();
    }
    if (failed) return;
    if (silence > config_.robot_watchdog_timeout) {
      Fail(Where() + " went silent: no answer to get-object-kinematics for " + FormatSeconds(silence) +
           " (robot-side watchdog " + FormatSeconds(config_.robot_watchdog_timeout) + ")");
      return;
    }
    if (pending || (was_fresh && !fresh) || now >= next_command) {
      SendMove(*client, command);
      next_command = now + Seconds(1.0 / config_.command_rate);
    }
    was_fresh = fresh;
    if (now >= next_query) {
      SendQuery(*client);
      next_query = now + Seconds(1.0 / config_.kinematics_rate);
    }
  }
}

bool DigitLink::Reconnect(const std::string& reason) {
  if (shutdown_) return false;
  const std::string lost = "connection to " + Where() + " lost: " + reason;
  if (!config_.reconnect) {
    Fail(lost);
    return false;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    stats_.connected = false;
    stats_.last_warning = lost + "; reconnecting";
  }
  double backoff = config_.reconnect_initial_backoff;
  std::string last_error;
  for (int attempt = 1; attempt <= config_.reconnect_max_attempts; ++attempt) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      if (cv_.wait_for(lock, Seconds(backoff), [this] { return shutdown_.load(); })) return false;
    }
    auto session = OpenDigitSession(config_, &shutdown_);
    if (session.ok()) {
      std::lock_guard<std::mutex> lock(mu_);
      client_ = session->client;
      ledger_ = session->ledger;
      pose_ = session->base_in_world;
      ++pose_seq_;
      last_pose_wall_ = last_diff_wall_ = Clock::now();
      last_diff_pose_ = pose_;
      bad_in_a_row_ = 0;
      ++stats_.reconnects;
      stats_.connected = true;
      stats_.last_warning = lost + "; reconnected after " + std::to_string(attempt) + " attempt(s)";
      return true;
    }
    last_error = session.error();
    backoff = std::min(2.0 * backoff, config_.reconnect_max_backoff);
    if (shutdown_) return false;
  }
  Fail(lost + "; reconnection failed after " + std::to_string(config_.reconnect_max_attempts) +
       " attempt(s), last: " + last_error);
  return false;
}

}  // namespace bipednav::sim
