// Small text helpers for DigitLink's error messages.
#pragma once

#include <cstdio>
#include <string>

namespace bipednav::sim {

/// "0.2 s", "1.5 s": a duration for a human-readable message.
inline std::string FormatSeconds(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g s", seconds);
  return buf;
}

}  // namespace bipednav::sim
