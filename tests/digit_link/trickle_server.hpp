// A TCP server on 127.0.0.1 that accepts connections and then answers the WebSocket opening
// handshake one byte every `byte_period` (a "slowloris" peer): a client must give up after its
// connect timeout rather than wait for the trickle to end.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace bipednav::sim::digit_test {

class TrickleServer {
 public:
  explicit TrickleServer(std::chrono::milliseconds byte_period = std::chrono::milliseconds(100)) {
    listen_fd_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
    socklen_t len = sizeof(addr);
    getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
    listen(listen_fd_, 4);
    thread_ = std::thread([this, byte_period] { Serve(byte_period); });
  }
  ~TrickleServer() {
    done_ = true;
    thread_.join();
    for (int fd : clients_) close(fd);
    close(listen_fd_);
  }
  TrickleServer(const TrickleServer&) = delete;
  TrickleServer& operator=(const TrickleServer&) = delete;

  std::uint16_t port() const { return port_; }

 private:
  void Serve(std::chrono::milliseconds byte_period) {
    const std::string reply = "HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n";
    std::vector<std::size_t> sent;
    while (!done_) {
      pollfd p{listen_fd_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(byte_period.count())) > 0) {
        clients_.push_back(accept(listen_fd_, nullptr, nullptr));
        sent.push_back(0);
      }
      for (std::size_t i = 0; i < clients_.size(); ++i) {
        if (sent[i] < reply.size() && send(clients_[i], &reply[sent[i]], 1, MSG_NOSIGNAL) == 1) ++sent[i];
      }
    }
  }

  int listen_fd_ = -1;
  std::uint16_t port_ = 0;
  std::vector<int> clients_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace bipednav::sim::digit_test
