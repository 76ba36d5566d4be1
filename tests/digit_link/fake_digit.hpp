// A fake Digit for tests: a WebSocket server on 127.0.0.1 at a free port speaking the subset of
// Agility's JSON API that DigitLink uses. It checks the subprotocol and the privilege handshake,
// integrates the commanded body-frame velocities into a planar pose (exact unicycle integration
// between commands, wall clock times `time_scale`), answers base kinematics queries, and can be
// told to misbehave. Replies and errors carry the reference number of the request they answer
// (the third element of `[type, {fields}, ref]`); a message type it does not know is answered
// with an `error` (and recorded as a violation), as a robot would.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "nav/common/pose2d.hpp"

namespace bipednav::sim::digit_test {

class FakeDigit {
 public:
  enum class PrivilegeMode {
    kGrant,      // answers with has=true
    kSilent,     // never answers
    kDeny,       // answers with has=false
    kError,      // answers ["error", {"info": ...}]
    kMalformed,  // answers with broken JSON
  };
  enum class KinematicsMode {
    kAnswer,
    kSilent,
    kError,      // every query answered with an error (its reference number)
    kErrorOnce,  // the next query answered with an error, then kAnswer again
    kMalformed,
  };

  struct Move {
    Twist2D velocity;
    bool privileged = false;  // the privilege was held when it arrived
    std::chrono::steady_clock::time_point when;
  };

  FakeDigit();  // listening when constructed
  ~FakeDigit();
  FakeDigit(const FakeDigit&) = delete;
  FakeDigit& operator=(const FakeDigit&) = delete;

  std::uint16_t port() const;

  // Behaviour (any time).
  void SetPrivilegeMode(PrivilegeMode mode);
  void SetKinematicsMode(KinematicsMode mode);
  void SetReplyDelay(std::chrono::milliseconds delay);  // every reply is sent this much later
  void SetSelectSubprotocol(bool select);               // false: accept without selecting it
  void SetRefuseMoves(bool refuse);                     // answer every action-move with an error
  void SetCloseOnOpen(bool close);                      // close each session as soon as it opens
  void SetPose(const Pose2D& pose);
  void SetTimeScale(double scale);  // world seconds per wall second
  void DropConnections();           // abrupt TCP close, no WebSocket close handshake
  void StopListening();             // refuse new connections from now on
  void SendRaw(const std::string& frame);  // to every open connection

  // Observations.
  Pose2D TruePose() const;   // integrated up to now
  std::vector<Move> Moves() const;
  int Connections() const;   // accepted WebSocket sessions
  int PrivilegeRequests() const;
  int KinematicsQueries() const;
  std::vector<std::string> ReceivedTypes() const;  // the type of every message received, in order
  bool SawSubprotocol() const;  // every client offered json-v1-agility
  std::vector<std::string> Violations() const;  // protocol errors the client made

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace bipednav::sim::digit_test
