// Reading the repository's own documentation in tests, so that examples and reference tables in
// docs/ are checked against the code instead of drifting from it.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace bipednav::docs {

/// The whole file as text; empty if it cannot be read.
inline std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The contents of every fenced code block whose opening fence is exactly "```" + info
/// (e.g. info "yaml" for a ```yaml block), in document order, without the fences.
inline std::vector<std::string> FencedBlocks(const std::string& markdown, const std::string& info) {
  std::vector<std::string> blocks;
  std::istringstream in(markdown);
  std::string line;
  bool inside = false;  // inside any fenced block
  bool wanted = false;  // ... and it is one of ours
  std::string current;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("```", 0) == 0) {
      if (!inside) {
        inside = true;
        wanted = line == "```" + info;
        current.clear();
      } else if (line == "```") {
        if (wanted) blocks.push_back(current);
        inside = wanted = false;
      }
      continue;
    }
    if (wanted) current += line + "\n";
  }
  return blocks;
}

/// The markdown text outside fenced code blocks (the prose, tables and links).
inline std::string OutsideFencedBlocks(const std::string& markdown) {
  std::string prose;
  std::istringstream in(markdown);
  std::string line;
  bool fenced = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      fenced = !fenced;
    } else if (!fenced) {
      prose += line + "\n";
    }
  }
  return prose;
}

}  // namespace bipednav::docs
