// Text from a user's file or a robot's message, made safe to put into one line of an error
// message: control characters are escaped (\n, \r, \t, \x07, ...) and the text is cut after
// `max_chars` characters with "..." appended, so a message never spans lines, never carries
// terminal escapes and never echoes a 10 MB value whole. The result has at most max_chars + 3
// characters (escapes count as what they print). Header-only.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <string>

namespace bipednav::sim::input {

inline std::string Printable(const std::string& text, std::size_t max_chars) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && out.size() < max_chars; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (i < text.size() || out.size() > max_chars) {
    out.resize(std::min(out.size(), max_chars));
    out += "...";
  }
  return out;
}

}  // namespace bipednav::sim::input
