#include <sstream>

#include "tools/report/report_render.hpp"

namespace bipednav::report {
namespace {

/// A table cell: pipes escaped, commands in backticks.
std::string MdCell(const Cell& c) {
  std::string t;
  for (char ch : c.text) t += ch == '|' ? std::string("\\|") : ch == '\n' ? std::string(" ") : std::string(1, ch);
  return c.code ? "`" + t + "`" : t;
}

}  // namespace

std::string RenderMarkdown(const std::string& title, const std::string& subtitle, const std::vector<Section>& sections,
                           const std::map<std::string, std::string>& plots) {
  std::ostringstream md;
  md << "# " << title << "\n\n";
  if (!subtitle.empty()) md << subtitle << "\n\n";
  for (const Section& s : sections) {
    md << "## " << s.heading << "\n\n";
    for (const std::string& p : s.paragraphs) md << p << "\n\n";
    for (const Table& t : s.tables) {
      md << "|";
      for (const std::string& h : t.header) md << " " << h << " |";
      md << "\n|";
      for (std::size_t i = 0; i < t.header.size(); ++i) md << "---|";
      md << "\n";
      for (const auto& row : t.rows) {
        md << "|";
        for (const Cell& c : row) md << " " << MdCell(c) << " |";
        md << "\n";
      }
      md << "\n";
    }
    for (std::size_t i = 0; i < s.plots.size(); ++i) {
      if (plots.count(s.plots[i]) == 0) continue;
      md << "![" << s.captions[i] << "](plots/" << s.plots[i] << ")\n\n";
    }
  }
  return md.str();
}

}  // namespace bipednav::report
