// FUZZ_CHECK(condition, message): an invariant of a fuzz target. A violated one prints the
// message and aborts, which libFuzzer (and the replay test) report as a failure with the input.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#define FUZZ_CHECK(condition, message)                                                         \
  do {                                                                                         \
    if (!(condition)) {                                                                        \
      std::fprintf(stderr, "FUZZ_CHECK failed at %s:%d: %s\n%s\n", __FILE__, __LINE__, #condition, \
                   std::string(message).substr(0, 2000).c_str());                               \
      std::abort();                                                                            \
    }                                                                                          \
  } while (false)

namespace bipednav::fuzz {

/// True when every line of `text` starts with `prefix` and none is longer than `max_line`.
inline bool LinesStartWith(const std::string& text, const std::string& prefix, std::size_t max_line) {
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if (text.compare(start, prefix.size(), prefix) != 0 || end - start > max_line) return false;
    start = end + 1;
  }
  return true;
}

}  // namespace bipednav::fuzz
