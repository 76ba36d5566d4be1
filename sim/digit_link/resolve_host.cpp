#include "sim/digit_link/resolve_host.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "sim/digit_link/text_format.hpp"

namespace bipednav::sim {
namespace {

struct Pending {
  std::mutex mu;
  std::condition_variable cv;
  bool done = false;
  Result<std::string> result = MakeError("not resolved");
};

Result<std::string> Lookup(const std::string& host) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* list = nullptr;
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &list);
  if (rc != 0) return MakeError("cannot resolve host '" + host + "': " + gai_strerror(rc));
  std::string v4;
  std::string v6;
  for (addrinfo* a = list; a != nullptr; a = a->ai_next) {
    char buf[INET6_ADDRSTRLEN] = {};
    if (a->ai_family == AF_INET && v4.empty()) {
      inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ai_addr)->sin_addr, buf, sizeof(buf));
      v4 = buf;
    } else if (a->ai_family == AF_INET6 && v6.empty()) {
      inet_ntop(AF_INET6, &reinterpret_cast<sockaddr_in6*>(a->ai_addr)->sin6_addr, buf, sizeof(buf));
      v6 = buf;
    }
  }
  freeaddrinfo(list);
  if (!v4.empty()) return v4;
  if (!v6.empty()) return v6;
  return MakeError("cannot resolve host '" + host + "': no IPv4 or IPv6 address");
}

}  // namespace

Result<std::string> ResolveHost(const std::string& host, double timeout_s, const std::atomic<bool>* stop) {
  in_addr a4{};
  in6_addr a6{};
  if (inet_pton(AF_INET, host.c_str(), &a4) == 1 || inet_pton(AF_INET6, host.c_str(), &a6) == 1) {
    return host;
  }
  auto pending = std::make_shared<Pending>();
  std::thread([pending, host] {
    Result<std::string> r = Lookup(host);
    std::lock_guard<std::mutex> lock(pending->mu);
    pending->result = std::move(r);
    pending->done = true;
    pending->cv.notify_all();
  }).detach();
  std::unique_lock<std::mutex> lock(pending->mu);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>(timeout_s));
  while (!pending->done) {
    if (stop != nullptr && stop->load()) return MakeError("stopped while resolving host '" + host + "'");
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      return MakeError("cannot resolve host '" + host + "': no answer from DNS within " + FormatSeconds(timeout_s));
    }
    pending->cv.wait_for(lock, std::min<std::chrono::steady_clock::duration>(deadline - now, std::chrono::milliseconds(50)));
  }
  return pending->result;
}

}  // namespace bipednav::sim
