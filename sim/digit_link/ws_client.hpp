// A minimal WebSocket client (websocketpp over standalone Asio, hidden behind a pimpl so users
// of DigitLink need neither header): one connection, text frames, an inbox of received frames.
//
// Threading: the Asio event loop runs on a thread owned by the client. Send() and Close() may be
// called from any thread; Receive() is meant for one consumer thread. Nothing here blocks longer
// than the timeouts passed in.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "nav/common/result.hpp"

namespace bipednav::sim {

struct WsConnectOptions {
  std::string address;      // numeric IPv4 or IPv6 address (see ResolveHost)
  std::uint16_t port = 8080;
  std::string subprotocol;  // required; the server must select it
  double timeout_s = 3.0;   // TCP connect + opening handshake
  const std::atomic<bool>* stop = nullptr;  // when it becomes true, Connect() gives up (50 ms checks)
};

class WsClient {
 public:
  /// Connects and completes the opening handshake, or returns why not (refused, timed out,
  /// subprotocol not accepted, ...).
  static Result<std::unique_ptr<WsClient>> Connect(const WsConnectOptions& options);
  ~WsClient();
  WsClient(const WsClient&) = delete;
  WsClient& operator=(const WsClient&) = delete;

  /// Queues a text frame. False (with `error` set) when the connection is not open.
  bool Send(const std::string& text, std::string* error = nullptr);

  /// Waits up to `timeout_s` for a received frame. False on timeout or when the connection has
  /// closed and the inbox is empty. Binary frames are delivered as "<binary frame of N bytes>".
  /// `arrived` (optional) gets the time the network thread received the frame: a consumer that
  /// was not scheduled for a while still sees when the robot spoke.
  bool Receive(std::string* frame, double timeout_s, std::chrono::steady_clock::time_point* arrived = nullptr);

  /// True while the connection is open.
  bool IsOpen() const;

  /// Why the connection closed (empty while open).
  std::string CloseReason() const;

  /// Starts the closing handshake, waits at most `grace_s` for it, then tears the socket down.
  /// Idempotent; the destructor calls it.
  void Close(double grace_s = 0.2);

  struct Impl;

 private:
  explicit WsClient(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bipednav::sim
