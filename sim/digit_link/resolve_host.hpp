// Host-name resolution with a hard time limit.
//
// getaddrinfo() cannot be cancelled and may block for many seconds on a broken DNS setup, so it
// runs on a detached helper thread; the caller waits at most `timeout_s` and then reports an
// error (the helper finishes on its own later). Numeric addresses return immediately.
#pragma once

#include <atomic>
#include <string>

#include "nav/common/result.hpp"

namespace bipednav::sim {

/// Resolves `host` to a numeric IPv4 (preferred) or IPv6 address string, within `timeout_s`
/// (sooner, with an error, once `stop` becomes true; it is checked every 50 ms).
Result<std::string> ResolveHost(const std::string& host, double timeout_s, const std::atomic<bool>* stop = nullptr);

}  // namespace bipednav::sim
