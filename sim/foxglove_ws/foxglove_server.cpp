#include "sim/foxglove_ws/foxglove_server.hpp"

#ifndef ASIO_STANDALONE
#define ASIO_STANDALONE  // websocketpp on standalone Asio, no Boost
#endif
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "sim/record/ws_protocol.hpp"

namespace bipednav::sim {

namespace ws = record::ws;
using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

struct FoxgloveServer::Impl {
  struct Outgoing {
    bool is_time = false;
    std::uint32_t subscription = 0;
    std::uint64_t time_ns = 0;
    std::shared_ptr<const std::string> payload;  // shared by every client that gets it
  };

  struct Client {
    std::map<std::uint32_t, std::size_t> subscriptions;  // subscription id -> channel
    std::deque<Outgoing> queue;
  };

  FoxgloveServerConfig config;
  std::vector<record::ChannelSpec> channels;
  std::string server_info, advertise;
  Server server;
  std::thread io;
  std::uint16_t port = 0;

  mutable std::mutex mu;
  std::map<Hdl, Client, std::owner_less<Hdl>> clients;
  std::vector<int> subscribers;  // per channel
  int clients_ever = 0;
  std::uint64_t dropped = 0;
  bool stopped = false;

  std::atomic<bool> drain_posted{false};
  std::unique_ptr<asio::steady_timer> retry;  // io thread only
  bool retry_armed = false;                   // io thread only

  void Push(Client& c, Outgoing o) {  // mu held
    c.queue.push_back(std::move(o));
    while (c.queue.size() > config.max_queued_messages) {
      c.queue.pop_front();
      ++dropped;
    }
  }

  void WakeDrain() {
    if (!drain_posted.exchange(true)) {
      asio::post(server.get_io_service(), [this] {
        drain_posted = false;
        Drain();
      });
    }
  }

  void SendText(Hdl hdl, const std::string& text) {
    websocketpp::lib::error_code ec;
    server.send(hdl, text, websocketpp::frame::opcode::text, ec);
  }

  // Event loop: hands each client as much of its queue as its socket buffer allows.
  void Drain() {
    std::vector<std::pair<Hdl, Outgoing>> batch;
    bool more = false;
    {
      std::lock_guard<std::mutex> lock(mu);
      for (auto& [hdl, c] : clients) {
        if (c.queue.empty()) continue;
        websocketpp::lib::error_code ec;
        auto con = server.get_con_from_hdl(hdl, ec);
        if (ec || !con || con->get_state() != websocketpp::session::state::open) {
          c.queue.clear();
          continue;
        }
        std::size_t buffered = con->get_buffered_amount();
        while (!c.queue.empty() && buffered < config.max_socket_buffer_bytes) {
          buffered += c.queue.front().payload ? c.queue.front().payload->size() + 13 : 9;
          batch.emplace_back(hdl, std::move(c.queue.front()));
          c.queue.pop_front();
        }
        more |= !c.queue.empty();
      }
    }
    for (const auto& [hdl, o] : batch) {
      const std::string frame = o.is_time ? ws::TimeFrame(o.time_ns) : ws::MessageDataFrame(o.subscription, o.time_ns, *o.payload);
      websocketpp::lib::error_code ec;
      server.send(hdl, frame, websocketpp::frame::opcode::binary, ec);  // a gone client: ignored
    }
    if (more && !retry_armed) {  // a slow client: look again shortly
      retry_armed = true;
      retry->expires_after(std::chrono::milliseconds(5));
      retry->async_wait([this](const asio::error_code& ec) {
        retry_armed = false;
        if (!ec) Drain();
      });
    }
  }

  void OnOpen(Hdl hdl) {
    {
      std::lock_guard<std::mutex> lock(mu);
      clients[hdl];
      ++clients_ever;
    }
    SendText(hdl, server_info);
    SendText(hdl, advertise);
  }

  void OnGone(Hdl hdl) {
    std::lock_guard<std::mutex> lock(mu);
    auto it = clients.find(hdl);
    if (it == clients.end()) return;
    for (const auto& [id, channel] : it->second.subscriptions) --subscribers[channel];
    clients.erase(it);
  }

  void OnMessage(Hdl hdl, Server::message_ptr msg) {
    if (msg->get_opcode() != websocketpp::frame::opcode::text) {
      SendText(hdl, ws::StatusJson(1, "binary client messages are not supported (no clientPublish)"));
      return;
    }
    const ws::ClientRequest r = ws::ParseClientRequest(msg->get_payload());
    std::vector<std::string> replies;
    {
      std::lock_guard<std::mutex> lock(mu);
      auto it = clients.find(hdl);
      if (it == clients.end()) return;
      Client& c = it->second;
      switch (r.kind) {
        case ws::ClientRequest::Kind::kSubscribe:
          for (const auto& [id, channel] : r.subscribe) {
            if (channel >= channels.size()) {
              replies.push_back(ws::StatusJson(2, "subscribe: no channel " + std::to_string(channel)));
            } else if (c.subscriptions.count(id) != 0) {
              replies.push_back(ws::StatusJson(2, "subscribe: subscription id " + std::to_string(id) + " is in use"));
            } else {
              c.subscriptions[id] = channel;
              ++subscribers[channel];
            }
          }
          break;
        case ws::ClientRequest::Kind::kUnsubscribe:
          for (const std::uint32_t id : r.unsubscribe) {
            auto s = c.subscriptions.find(id);
            if (s == c.subscriptions.end()) continue;
            --subscribers[s->second];
            c.subscriptions.erase(s);
            c.queue.erase(std::remove_if(c.queue.begin(), c.queue.end(),
                                         [id](const Outgoing& o) { return !o.is_time && o.subscription == id; }),
                          c.queue.end());
          }
          break;
        case ws::ClientRequest::Kind::kUnsupported:
          replies.push_back(ws::StatusJson(1, "operation '" + r.detail + "' is not supported by bipednav"));
          break;
        case ws::ClientRequest::Kind::kInvalid:
          replies.push_back(ws::StatusJson(2, "invalid request: " + r.detail));
          break;
      }
    }
    for (const std::string& text : replies) SendText(hdl, text);
  }
};

FoxgloveServer::FoxgloveServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Result<std::unique_ptr<FoxgloveServer>> FoxgloveServer::Create(const FoxgloveServerConfig& config,
                                                               const std::vector<record::ChannelSpec>& channels) {
  if (config.max_queued_messages == 0) return MakeError("Foxglove server: max_queued_messages must be > 0");
  asio::error_code aec;
  const asio::ip::address address = asio::ip::make_address(config.bind_address, aec);
  if (aec) return MakeError("'" + config.bind_address + "' is not a numeric IPv4 or IPv6 address");
  auto impl = std::make_unique<Impl>();
  Impl* self = impl.get();
  self->config = config;
  self->channels = channels;
  self->subscribers.assign(channels.size(), 0);
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  self->server_info = ws::ServerInfoJson(config.name, std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(now).count()));
  self->advertise = ws::AdvertiseJson(channels);
  Server& s = self->server;
  s.clear_access_channels(websocketpp::log::alevel::all);
  s.clear_error_channels(websocketpp::log::elevel::all);
  websocketpp::lib::error_code ec;
  s.init_asio(ec);
  if (ec) return MakeError("Foxglove server: " + ec.message());
  s.set_reuse_addr(true);
  s.set_socket_init_handler([](Hdl, asio::ip::tcp::socket& socket) {
    asio::error_code ignored;
    socket.set_option(asio::ip::tcp::no_delay(true), ignored);
  });
  s.set_validate_handler([self](Hdl hdl) {
    auto con = self->server.get_con_from_hdl(hdl);
    const auto& offered = con->get_requested_subprotocols();
    if (std::find(offered.begin(), offered.end(), ws::kSubprotocol) == offered.end()) return false;
    con->select_subprotocol(ws::kSubprotocol);
    return true;
  });
  s.set_open_handler([self](Hdl hdl) { self->OnOpen(hdl); });
  s.set_close_handler([self](Hdl hdl) { self->OnGone(hdl); });
  s.set_fail_handler([self](Hdl hdl) { self->OnGone(hdl); });
  s.set_message_handler([self](Hdl hdl, Server::message_ptr msg) { self->OnMessage(hdl, msg); });
  s.listen(asio::ip::tcp::endpoint(address, config.port), ec);
  const std::string where = config.bind_address + ":" + std::to_string(config.port);
  if (ec) return MakeError("cannot listen on " + where + ": " + ec.message());
  self->port = s.get_local_endpoint(ec).port();
  if (ec) return MakeError("cannot listen on " + where + ": " + ec.message());
  s.start_accept(ec);
  if (ec) return MakeError("cannot accept on " + where + ": " + ec.message());
  self->retry = std::make_unique<asio::steady_timer>(s.get_io_service());
  s.start_perpetual();
  self->io = std::thread([self] {
    asio::error_code run_ec;
    self->server.get_io_service().run(run_ec);
  });
  return std::unique_ptr<FoxgloveServer>(new FoxgloveServer(std::move(impl)));
}

FoxgloveServer::~FoxgloveServer() { Stop(); }

bool FoxgloveServer::Wants(std::size_t channel) const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return !impl_->stopped && channel < impl_->subscribers.size() && impl_->subscribers[channel] > 0;
}

void FoxgloveServer::Publish(std::size_t channel, std::uint64_t time_ns, const std::string& payload) {
  if (!Wants(channel)) return;
  auto shared = std::make_shared<const std::string>(payload);
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    for (auto& [hdl, c] : impl_->clients) {
      for (const auto& [id, ch] : c.subscriptions) {
        if (ch == channel) impl_->Push(c, Impl::Outgoing{false, id, time_ns, shared});
      }
    }
  }
  impl_->WakeDrain();
}

void FoxgloveServer::SetTime(std::uint64_t time_ns) {
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    if (impl_->stopped || impl_->clients.empty()) return;
    for (auto& [hdl, c] : impl_->clients) impl_->Push(c, Impl::Outgoing{true, 0, time_ns, nullptr});
  }
  impl_->WakeDrain();
}

std::uint16_t FoxgloveServer::port() const { return impl_->port; }

int FoxgloveServer::clients() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return static_cast<int>(impl_->clients.size());
}

int FoxgloveServer::clients_ever() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->clients_ever;
}

std::uint64_t FoxgloveServer::dropped() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->dropped;
}

void FoxgloveServer::Stop() {
  Impl* self = impl_.get();
  {
    std::lock_guard<std::mutex> lock(self->mu);
    if (self->stopped) return;
    self->stopped = true;
  }
  using Clock = std::chrono::steady_clock;
  auto wait_until = [self](const Clock::time_point deadline, auto done) {
    while (Clock::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(self->mu);
        if (done()) return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  };
  self->WakeDrain();
  wait_until(Clock::now() + std::chrono::milliseconds(500), [self] {
    return std::all_of(self->clients.begin(), self->clients.end(), [](const auto& c) { return c.second.queue.empty(); });
  });
  asio::post(self->server.get_io_service(), [self] {
    websocketpp::lib::error_code ec;
    self->server.stop_listening(ec);
    std::vector<Hdl> open;
    {
      std::lock_guard<std::mutex> lock(self->mu);
      for (const auto& [hdl, c] : self->clients) open.push_back(hdl);
    }
    for (const Hdl& hdl : open) self->server.close(hdl, websocketpp::close::status::going_away, "the run ended", ec);
  });
  wait_until(Clock::now() + std::chrono::seconds(1), [self] { return self->clients.empty(); });
  self->server.stop_perpetual();
  self->server.stop();
  if (self->io.joinable()) self->io.join();
}

}  // namespace bipednav::sim
