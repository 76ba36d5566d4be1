// Renders report sections (report_sections.hpp): Markdown for summary.md (plots as links to
// plots/NAME.png) and one self-contained HTML page for index.html (plots embedded as base64 PNG
// data URIs, styles inline, no scripts, nothing fetched).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tools/report/report_sections.hpp"

namespace bipednav::report {

/// `plots`: the PNGs that exist, by name (content unused here).
std::string RenderMarkdown(const std::string& title, const std::string& subtitle, const std::vector<Section>& sections,
                           const std::map<std::string, std::string>& plots);

/// `plots`: name -> PNG bytes.
std::string RenderHtml(const std::string& title, const std::string& subtitle, const std::vector<Section>& sections,
                       const std::map<std::string, std::string>& plots);

}  // namespace bipednav::report
