// Parsing of the `--digit-host HOST[:PORT]` argument into a host name and a TCP port.
//
// Accepted forms: `name`, `name:port`, `1.2.3.4`, `1.2.3.4:port`, `[v6addr]`, `[v6addr]:port`.
// A host is a DNS name (letters, digits, '-', '.', labels of 1..63 characters, not starting or
// ending with '-'), a dotted IPv4 address, or a bracketed IPv6 address. The port is a decimal
// number in 1..65535; without one, `default_port` is used (Agility's JSON API listens on 8080).
#pragma once

#include <cstdint>
#include <string>

#include "nav/common/result.hpp"

namespace bipednav::sim {

struct HostPort {
  std::string host;     // without brackets for IPv6 (e.g. "::1")
  std::uint16_t port = 8080;

  /// "host:port", with brackets around an IPv6 host.
  std::string ToString() const;
};

/// Parses "HOST[:PORT]"; errors name the offending text and what is wrong with it.
Result<HostPort> ParseHostPort(const std::string& text, std::uint16_t default_port = 8080);

/// True if `host` is a valid DNS name, dotted IPv4 address or (unbracketed) IPv6 address.
bool IsValidHost(const std::string& host);

}  // namespace bipednav::sim
