// Shared helpers of the DigitLink tests: a config pointing at a FakeDigit with short timeouts,
// and a loop that drives a controller the way the run loop does (Update every few ms).
#pragma once

#include <chrono>
#include <cmath>
#include <thread>

#include "sim/digit_link/digit_link.hpp"
#include "tests/digit_link/fake_digit.hpp"

namespace bipednav::sim::digit_test {

/// Short handshake timeouts; a lenient robot-side watchdog (1 s) so that a loaded test machine
/// does not trip it (the tests of the watchdog set the real 0.2 s).
inline DigitLinkConfig FakeConfig(const FakeDigit& fake) {
  DigitLinkConfig c;
  c.host = "127.0.0.1";
  c.port = fake.port();
  c.connect_timeout = 2.0;
  c.privilege_timeout = 2.0;
  c.first_pose_timeout = 1.0;
  c.robot_watchdog_timeout = 1.0;
  return c;
}

/// Calls `step()` then Update(now) every 5 ms until `done()` is true or `limit_s` wall seconds
/// pass (a safety bound, not a timing assertion). Returns whether `done()` became true.
template <typename Step, typename Done>
bool Drive(WalkingController& controller, double limit_s, const Step& step, const Done& done) {
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    step(t);
    controller.Update(t);
    if (done()) return true;
    if (t > limit_s) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

/// The velocity of the latest action-move the fake received; NaN before the first one.
inline Twist2D LastVelocity(const FakeDigit& fake) {
  const auto moves = fake.Moves();
  if (moves.empty()) return Twist2D{std::nan(""), std::nan(""), std::nan("")};
  return moves.back().velocity;
}

/// After Stop(): waits until the fake has received a zero-velocity command.
inline bool WaitUntilStopped(WalkingController& controller, const FakeDigit& fake) {
  return Drive(controller, 2.0, [](double) {}, [&] {
    const auto moves = fake.Moves();
    if (moves.empty()) return false;
    const Twist2D& v = moves.back().velocity;
    return v.vx == 0.0 && v.vy == 0.0 && v.wz == 0.0;
  });
}

inline Eigen::Vector3d PositionOf(const WalkingController& controller) {
  const BaseState s = controller.State();
  return s.base_in_world.translation();
}

inline double YawOf(const BaseState& s) {
  return std::atan2(s.base_in_world.linear()(1, 0), s.base_in_world.linear()(0, 0));
}

}  // namespace bipednav::sim::digit_test
