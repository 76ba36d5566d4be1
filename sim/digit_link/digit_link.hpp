// DigitLink: the real Digit (or Agility's simulator) behind the walking-controller interface,
// over Agility's JSON API (docs/architecture.md: ws://HOST:8080, subprotocol `json-v1-agility`).
//
// Create() connects, obtains the `change-action-command` privilege and reads the first base
// pose, or fails with a message naming host:port and the step that failed (digit_session.hpp).
// Afterwards a background thread (wall clock, the robot is real):
//   - sends `action-move` with the latest body-frame command (vx, vy, wz) at once when it
//     changes and again at `command_rate`; commands are clamped to max_vel_* first;
//   - navigator-side watchdog: when SetVelocityCommand() has not been called for
//     `watchdog_timeout`, it sends zero velocity (and keeps doing so) until a new command arrives;
//   - queries `get-object-kinematics` of the base in the world frame at `kinematics_rate`;
//   - robot-side watchdog: when no kinematics reply has arrived for `robot_watchdog_timeout`
//     (the robot or the network went silent), it sends zero velocity at once and the link fails;
//   - every request carries a reference number (request_ledger.hpp): an `error` about the
//     privilege request or a motion command, a `privileges` message without our privilege, the
//     robot-side watchdog, `max_consecutive_bad_messages` malformed frames in a row or an
//     exception fail the link; an error about a kinematics query or about no request of ours is a
//     warning (Stats().last_warning);
//   - on a lost connection reconnects with exponential back-off if configured (a new session
//     starts with a zero-velocity command), else — or when the attempts run out — fails.
// Whenever the link fails, stops (Stop(), the destructor) or its thread ends, a zero-velocity
// command goes out first if the socket is still open.
// Update(now) never blocks: it reports that health (ok=false with the reason ends the run) and
// stamps newly received poses with the sim time `now`. State().velocity is the body-frame twist
// from finite differences of consecutive reported poses.
#pragma once

#include <Eigen/Geometry>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "nav/common/result.hpp"
#include "sim/controller/walking_controller.hpp"
#include "sim/digit_link/agility_messages.hpp"
#include "sim/digit_link/digit_link_config.hpp"
#include "sim/digit_link/digit_session.hpp"
#include "sim/digit_link/request_ledger.hpp"

namespace bipednav::sim {

/// Counters for logs and tests; `last_warning` is the latest non-fatal problem.
struct DigitLinkStats {
  bool connected = false;
  std::int64_t commands_sent = 0;       // action-move frames
  std::int64_t zero_commands_sent = 0;  // of which zero velocity
  std::int64_t kinematics_replies = 0;
  std::int64_t malformed_messages = 0;
  std::int64_t unexpected_messages = 0;  // well-formed but not used (events, status, ...)
  std::int64_t error_replies = 0;      // `error` messages (fatal or not)
  std::int64_t watchdog_trips = 0;     // navigator side: fresh command -> stale transitions
  std::int64_t reconnects = 0;      // successful reconnections
  std::string last_warning;
};

class DigitLink final : public WalkingController {
 public:
  /// Connects (digit_session.hpp); gives up early once `stop` becomes true. `stop` must outlive
  /// the link's creation only.
  static Result<std::unique_ptr<DigitLink>> Create(const DigitLinkConfig& config, const std::atomic<bool>* stop = nullptr);
  ~DigitLink() override;  // sends zero velocity if still connected, closes; joins the thread
  DigitLink(const DigitLink&) = delete;
  DigitLink& operator=(const DigitLink&) = delete;

  std::string Name() const override { return "digit"; }
  void SetVelocityCommand(const Twist2D& command, double now) override;
  ControllerStatus Update(double now) override;
  BaseState State() const override;
  bool RequiresRealtime() const override { return true; }
  bool ReportsOwnEstimate() const override { return true; }
  void Stop(double now) override;

  DigitLinkStats Stats() const;
  const DigitLinkConfig& config() const { return config_; }

 private:
  using Clock = std::chrono::steady_clock;
  DigitLink(const DigitLinkConfig& config, DigitSession session);

  void Run();                                      // the background thread
  void Loop();                                     // Run() without the exception guard
  bool Reconnect(const std::string& reason);       // false: give up (failed or shutting down)
  void HandleFrame(const std::string& frame, Clock::time_point now);
  void OnPose(const Eigen::Isometry3d& pose, Clock::time_point now);
  void Fail(const std::string& message);           // marks the link failed (first reason wins)
  void SendMove(WsClient& client, const Twist2D& command);
  void SendQuery(WsClient& client);
  void OnError(const agility::Message& error);     // attributes an `error` (locked by caller)
  std::shared_ptr<WsClient> CurrentClient() const;
  Twist2D Clamp(const Twist2D& command) const;
  std::string Where() const;

  const DigitLinkConfig config_;
  mutable std::mutex mu_;
  std::condition_variable cv_;  // wakes back-off waits on shutdown
  std::shared_ptr<WsClient> client_;
  RequestLedger ledger_;  // guarded by mu_

  // Command side (guarded by mu_).
  Twist2D command_;
  Clock::time_point command_wall_{};
  bool have_command_ = false;
  bool command_pending_ = false;

  // Robot side (guarded by mu_).
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  Twist2D velocity_;
  std::uint64_t pose_seq_ = 0;
  std::uint64_t stamped_seq_ = 0;
  double stamp_ = 0.0;
  Clock::time_point last_pose_wall_{};
  Eigen::Isometry3d last_diff_pose_ = Eigen::Isometry3d::Identity();
  Clock::time_point last_diff_wall_{};

  // Health (guarded by mu_).
  bool failed_ = false;
  std::string failure_;
  DigitLinkStats stats_;
  int bad_in_a_row_ = 0;

  std::atomic<bool> shutdown_{false};
  std::thread worker_;
};

}  // namespace bipednav::sim
