#include <sstream>

#include "sim/record/base64.hpp"
#include "tools/report/report_render.hpp"

namespace bipednav::report {
namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// The table cell's class: outcomes coloured, numbers right-aligned.
std::string CellClass(const Cell& c) {
  if (c.code) return "";
  if (c.text == "succeeded") return " class=\"ok\"";
  if (c.text == "collision" || c.text == "crashed") return " class=\"bad\"";
  if (c.text == "timeout" || c.text == "failed") return " class=\"warn\"";
  return "";
}

constexpr const char* kStyle = R"(
body { font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #1d2330; margin: 0; background: #f4f6fa; }
header { background: #1d2c4d; color: #fff; padding: 28px 40px 22px; }
header h1 { margin: 0 0 6px; font-size: 26px; }
header p { margin: 0; opacity: .85; }
main { max-width: 1180px; margin: 0 auto; padding: 8px 32px 48px; }
section { background: #fff; border-radius: 10px; box-shadow: 0 1px 3px rgba(0,0,0,.08); margin: 22px 0; padding: 18px 24px; }
h2 { margin: 4px 0 12px; font-size: 19px; color: #1d2c4d; }
table { border-collapse: collapse; width: 100%; margin: 8px 0 14px; font-size: 13.5px; }
th { text-align: left; background: #eef1f7; padding: 7px 9px; border-bottom: 2px solid #d5dbe7; }
td { padding: 6px 9px; border-bottom: 1px solid #e6e9f0; vertical-align: top; }
tr:nth-child(even) td { background: #fafbfd; }
code { font: 12px ui-monospace, Menlo, Consolas, monospace; background: #f0f2f6; padding: 2px 4px; border-radius: 4px; word-break: break-all; }
.ok { color: #1b7a3a; font-weight: 600; } .bad { color: #b3261e; font-weight: 600; } .warn { color: #a15c00; font-weight: 600; }
figure { margin: 10px 0; } figure img { max-width: 100%; border: 1px solid #e6e9f0; border-radius: 6px; }
figcaption { font-size: 13px; color: #5a6375; }
.worlds { display: grid; grid-template-columns: repeat(auto-fill, minmax(340px, 1fr)); gap: 12px; }
)";

}  // namespace

std::string RenderHtml(const std::string& title, const std::string& subtitle, const std::vector<Section>& sections,
                       const std::map<std::string, std::string>& plots) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << Escape(title)
    << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<header><h1>" << Escape(title) << "</h1><p>"
    << Escape(subtitle) << "</p></header>\n<main>\n";
  for (const Section& s : sections) {
    h << "<section>\n<h2>" << Escape(s.heading) << "</h2>\n";
    for (const std::string& p : s.paragraphs) h << "<p>" << Escape(p) << "</p>\n";
    for (const Table& t : s.tables) {
      h << "<table>\n<tr>";
      for (const std::string& head : t.header) h << "<th>" << Escape(head) << "</th>";
      h << "</tr>\n";
      for (const auto& row : t.rows) {
        h << "<tr>";
        for (const Cell& c : row) {
          h << "<td" << CellClass(c) << ">" << (c.code ? "<code>" : "") << Escape(c.text) << (c.code ? "</code>" : "")
            << "</td>";
        }
        h << "</tr>\n";
      }
      h << "</table>\n";
    }
    const bool grid = s.plots.size() > 1;
    if (grid) h << "<div class=\"worlds\">\n";
    for (std::size_t i = 0; i < s.plots.size(); ++i) {
      const auto png = plots.find(s.plots[i]);
      if (png == plots.end()) continue;
      h << "<figure><img alt=\"" << Escape(s.captions[i]) << "\" src=\"data:image/png;base64,"
        << sim::record::Base64(png->second) << "\"><figcaption>" << Escape(s.captions[i]) << "</figcaption></figure>\n";
    }
    if (grid) h << "</div>\n";
    h << "</section>\n";
  }
  h << "</main>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace bipednav::report
