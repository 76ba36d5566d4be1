#include "sim/digit_link/ws_client.hpp"

#ifndef ASIO_STANDALONE
#define ASIO_STANDALONE  // websocketpp on standalone Asio, no Boost
#endif
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "sim/digit_link/text_format.hpp"

namespace bipednav::sim {

using Endpoint = websocketpp::client<websocketpp::config::asio_client>;

struct WsClient::Impl {
  enum class Phase { kConnecting, kOpen, kClosed };

  Endpoint endpoint;
  std::thread io_thread;
  websocketpp::connection_hdl hdl;
  std::string uri;

  mutable std::mutex mu;
  std::condition_variable cv;
  Phase phase = Phase::kConnecting;
  std::string close_reason;
  struct Received {
    std::string frame;
    std::chrono::steady_clock::time_point arrived;
  };
  std::deque<Received> inbox;
  bool torn_down = false;

  void MarkClosed(const std::string& reason) {
    std::lock_guard<std::mutex> lock(mu);
    if (phase != Phase::kClosed) close_reason = reason;
    phase = Phase::kClosed;
    cv.notify_all();
  }

  void TearDown() {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (torn_down) return;
      torn_down = true;
    }
    endpoint.stop_perpetual();
    endpoint.stop();
    if (io_thread.joinable()) io_thread.join();
    MarkClosed("connection closed locally");
  }
};

namespace {

std::string FailReason(Endpoint& endpoint, websocketpp::connection_hdl hdl) {
  websocketpp::lib::error_code ec;
  auto con = endpoint.get_con_from_hdl(hdl, ec);
  if (ec || !con) return "connection failed";
  std::string reason = con->get_ec().message();
  const auto transport = con->get_transport_ec();
  if (transport && transport.message() != reason) reason += " (" + transport.message() + ")";
  const int status = static_cast<int>(con->get_response_code());
  if (status != 0 && status != 101) {
    reason += "; HTTP status " + std::to_string(status) + " " + con->get_response_msg();
  }
  return reason;
}

std::string CloseText(Endpoint& endpoint, websocketpp::connection_hdl hdl) {
  websocketpp::lib::error_code ec;
  auto con = endpoint.get_con_from_hdl(hdl, ec);
  if (ec || !con) return "connection closed";
  const auto code = con->get_remote_close_code();
  std::string text = "connection closed by the robot (close code " + std::to_string(code);
  if (!con->get_remote_close_reason().empty()) text += ": " + con->get_remote_close_reason();
  text += ")";
  if (code == websocketpp::close::status::abnormal_close || code == websocketpp::close::status::no_status) {
    text = "connection dropped without a close handshake";
    const auto transport = con->get_transport_ec();
    if (transport) text += " (" + transport.message() + ")";
  }
  return text;
}

}  // namespace

WsClient::WsClient(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

WsClient::~WsClient() { Close(); }

Result<std::unique_ptr<WsClient>> WsClient::Connect(const WsConnectOptions& options) {
  // The client owns the endpoint; it is created first so that it outlives `con` below (a
  // connection must never outlive the endpoint's io_context).
  std::unique_ptr<WsClient> client(new WsClient(std::make_unique<Impl>()));
  Impl* self = client->impl_.get();
  const bool v6 = options.address.find(':') != std::string::npos;
  self->uri = "ws://" + (v6 ? "[" + options.address + "]" : options.address) + ":" +
              std::to_string(options.port) + "/";
  websocketpp::lib::error_code ec;
  self->endpoint.clear_access_channels(websocketpp::log::alevel::all);
  self->endpoint.clear_error_channels(websocketpp::log::elevel::all);
  self->endpoint.init_asio(ec);
  if (ec) return MakeError("cannot initialise the WebSocket client: " + ec.message());
  self->endpoint.start_perpetual();

  auto con = self->endpoint.get_connection(self->uri, ec);
  if (ec) return MakeError("invalid WebSocket address " + self->uri + ": " + ec.message());
  con->add_subprotocol(options.subprotocol, ec);
  if (ec) return MakeError("invalid WebSocket subprotocol '" + options.subprotocol + "': " + ec.message());
  const auto timeout_ms = static_cast<long>(options.timeout_s * 1000.0);
  con->set_open_handshake_timeout(timeout_ms);
  con->set_close_handshake_timeout(500);
  con->set_open_handler([self](websocketpp::connection_hdl) {
    std::lock_guard<std::mutex> lock(self->mu);
    if (self->phase == Impl::Phase::kConnecting) self->phase = Impl::Phase::kOpen;
    self->cv.notify_all();
  });
  con->set_fail_handler([self](websocketpp::connection_hdl h) { self->MarkClosed(FailReason(self->endpoint, h)); });
  con->set_close_handler([self](websocketpp::connection_hdl h) { self->MarkClosed(CloseText(self->endpoint, h)); });
  con->set_message_handler([self](websocketpp::connection_hdl, Endpoint::message_ptr msg) {
    std::string frame = msg->get_opcode() == websocketpp::frame::opcode::text
                            ? msg->get_payload()
                            : "<binary frame of " + std::to_string(msg->get_payload().size()) + " bytes>";
    std::lock_guard<std::mutex> lock(self->mu);
    self->inbox.push_back(Impl::Received{std::move(frame), std::chrono::steady_clock::now()});
    self->cv.notify_all();
  });
  self->hdl = con->get_handle();
  self->endpoint.connect(con);
  self->io_thread = std::thread([self] {
    try {
      self->endpoint.run();
    } catch (const std::exception& e) {
      self->MarkClosed(std::string("WebSocket event loop failed: ") + e.what());
    }
  });

  std::unique_lock<std::mutex> lock(self->mu);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>(options.timeout_s));
  bool finished = false;
  bool stopped = false;
  while (!finished && !stopped && std::chrono::steady_clock::now() < deadline) {
    finished = self->cv.wait_for(lock, std::chrono::milliseconds(50),
                                 [self] { return self->phase != Impl::Phase::kConnecting; });
    stopped = options.stop != nullptr && options.stop->load();
  }
  const Impl::Phase phase = self->phase;
  const std::string reason = self->close_reason;
  lock.unlock();
  if (stopped && !finished) return MakeError("stopped while connecting to " + self->uri);
  if (!finished) {
    // websocketpp's own open-handshake timer (same length) usually fires first ("timed out");
    // when this loop's deadline wins the race the message must say the same thing.
    return MakeError("connecting to " + self->uri + " timed out after " + FormatSeconds(options.timeout_s) +
                     " (host unreachable or not answering)");
  }
  if (phase != Impl::Phase::kOpen) return MakeError("cannot connect to " + self->uri + ": " + reason);
  const std::string selected = con->get_response_header("Sec-WebSocket-Protocol");
  if (selected != options.subprotocol) {
    return MakeError("WebSocket server at " + self->uri + " did not accept subprotocol '" +
                     options.subprotocol + "'" + (selected.empty() ? "" : " (it chose '" + selected + "')") +
                     ": is this an Agility JSON API endpoint?");
  }
  return client;
}

bool WsClient::Send(const std::string& text, std::string* error) {
  websocketpp::lib::error_code ec;
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    if (impl_->phase != Impl::Phase::kOpen) {
      if (error) *error = "not connected: " + impl_->close_reason;
      return false;
    }
  }
  impl_->endpoint.send(impl_->hdl, text, websocketpp::frame::opcode::text, ec);
  if (ec) {
    if (error) *error = "send failed: " + ec.message();
    return false;
  }
  return true;
}

bool WsClient::Receive(std::string* frame, double timeout_s, std::chrono::steady_clock::time_point* arrived) {
  std::unique_lock<std::mutex> lock(impl_->mu);
  impl_->cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [this] {
    return !impl_->inbox.empty() || impl_->phase == Impl::Phase::kClosed;
  });
  if (impl_->inbox.empty()) return false;
  *frame = std::move(impl_->inbox.front().frame);
  if (arrived != nullptr) *arrived = impl_->inbox.front().arrived;
  impl_->inbox.pop_front();
  return true;
}

bool WsClient::IsOpen() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->phase == Impl::Phase::kOpen;
}

std::string WsClient::CloseReason() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->phase == Impl::Phase::kClosed ? impl_->close_reason : std::string();
}

void WsClient::Close(double grace_s) {
  if (!impl_) return;
  bool open = false;
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    if (impl_->torn_down) return;
    open = impl_->phase == Impl::Phase::kOpen;
  }
  if (open) {
    websocketpp::lib::error_code ec;
    impl_->endpoint.close(impl_->hdl, websocketpp::close::status::normal, "client closing", ec);
    std::unique_lock<std::mutex> lock(impl_->mu);
    impl_->cv.wait_for(lock, std::chrono::duration<double>(grace_s),
                       [this] { return impl_->phase == Impl::Phase::kClosed; });
  }
  impl_->TearDown();
}

}  // namespace bipednav::sim
