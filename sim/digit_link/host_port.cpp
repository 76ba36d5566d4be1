#include "sim/digit_link/host_port.hpp"

#include <arpa/inet.h>

#include <cctype>

namespace bipednav::sim {
namespace {

bool IsValidIpv6(const std::string& host) {
  in6_addr addr{};
  return inet_pton(AF_INET6, host.c_str(), &addr) == 1;
}

bool IsAllDigitsAndDots(const std::string& s) {
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != '.') return false;
  }
  return true;
}

bool IsValidDnsName(std::string host) {
  if (!host.empty() && host.back() == '.') host.pop_back();  // fully qualified form
  if (host.empty() || host.size() > 253) return false;
  std::size_t start = 0;
  while (true) {
    std::size_t end = host.find('.', start);
    if (end == std::string::npos) end = host.size();
    const std::size_t len = end - start;
    if (len == 0 || len > 63) return false;
    if (host[start] == '-' || host[end - 1] == '-') return false;
    for (std::size_t i = start; i < end; ++i) {
      const auto c = static_cast<unsigned char>(host[i]);
      if (!std::isalnum(c) && c != '-') return false;
    }
    if (end == host.size()) return true;
    start = end + 1;
  }
}

Result<std::uint16_t> ParsePort(const std::string& text, const std::string& port) {
  if (port.empty()) return MakeError("'" + text + "': missing port number after ':'");
  if (port.size() > 5) return MakeError("'" + text + "': port '" + port + "' is out of range 1..65535");
  long value = 0;
  for (char c : port) {
    if (!std::isdigit(static_cast<unsigned char>(c))) {
      return MakeError("'" + text + "': port '" + port + "' is not a decimal number");
    }
    value = value * 10 + (c - '0');
  }
  if (value < 1 || value > 65535) {
    return MakeError("'" + text + "': port '" + port + "' is out of range 1..65535");
  }
  return static_cast<std::uint16_t>(value);
}

}  // namespace

std::string HostPort::ToString() const {
  const bool v6 = host.find(':') != std::string::npos;
  return (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

bool IsValidHost(const std::string& host) {
  if (host.empty()) return false;
  if (host.find(':') != std::string::npos) return IsValidIpv6(host);
  if (IsAllDigitsAndDots(host)) {
    in_addr addr{};
    return inet_pton(AF_INET, host.c_str(), &addr) == 1;
  }
  return IsValidDnsName(host);
}

Result<HostPort> ParseHostPort(const std::string& text, std::uint16_t default_port) {
  if (text.empty()) return MakeError("empty Digit host (expected HOST[:PORT])");
  if (const std::size_t scheme = text.find("://"); scheme != std::string::npos) {
    return MakeError("'" + text + "': give HOST[:PORT] without the '" + text.substr(0, scheme + 3) +
                     "' scheme (the link speaks ws:// itself), e.g. 127.0.0.1:8080");
  }
  HostPort out;
  out.port = default_port;
  std::string port_text;
  bool has_port = false;
  if (text.front() == '[') {
    const std::size_t close = text.find(']');
    if (close == std::string::npos) return MakeError("'" + text + "': missing ']' after IPv6 address");
    out.host = text.substr(1, close - 1);
    const std::string rest = text.substr(close + 1);
    if (!rest.empty()) {
      if (rest.front() != ':') return MakeError("'" + text + "': expected ':PORT' after ']'");
      port_text = rest.substr(1);
      has_port = true;
    }
    if (!IsValidIpv6(out.host)) return MakeError("'" + text + "': '" + out.host + "' is not an IPv6 address");
  } else {
    const std::size_t first = text.find(':');
    if (first != std::string::npos && text.find(':', first + 1) != std::string::npos) {
      return MakeError("'" + text + "': an IPv6 address must be written in brackets, e.g. [::1]:8080");
    }
    out.host = text.substr(0, first);
    if (first != std::string::npos) {
      port_text = text.substr(first + 1);
      has_port = true;
    }
    if (out.host.empty()) return MakeError("'" + text + "': missing host name before ':'");
    if (!IsValidHost(out.host)) {
      return MakeError("'" + text + "': '" + out.host +
                       "' is not a valid host name or IPv4 address");
    }
  }
  if (has_port) {
    auto port = ParsePort(text, port_text);
    if (!port.ok()) return MakeError(port.error());
    out.port = *port;
  }
  return out;
}

}  // namespace bipednav::sim
