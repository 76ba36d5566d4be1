// Rendering: the Markdown tables and links, and an HTML page that holds everything itself
// (images as data URIs, nothing fetched, text escaped).
#include <gtest/gtest.h>

#include "tools/report/report_render.hpp"

namespace bipednav::report {
namespace {

std::vector<Section> Sections() {
  Section s;
  s.heading = "Outcomes <all>";
  s.paragraphs = {"a & b"};
  s.tables = {Table{{"family", "runs"}, {{{"forest"}, {"4"}}, {{"a|b"}, {"bipednav run x.yaml --seed 1", true}}}}};
  s.plots = {"rates.png", "missing.png"};
  s.captions = {"Rates", "Missing"};
  return {s};
}

TEST(Render, MarkdownTablesAndExistingPlotsOnly) {
  const std::string md = RenderMarkdown("Title", "sub", Sections(), {{"rates.png", "PNG"}});
  EXPECT_NE(md.find("# Title\n\nsub\n\n## Outcomes <all>\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| family | runs |\n|---|---|\n| forest | 4 |\n| a\\|b | `bipednav run x.yaml --seed 1` |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("![Rates](plots/rates.png)"), std::string::npos);
  EXPECT_EQ(md.find("missing.png"), std::string::npos);
}

TEST(Render, HtmlIsSelfContainedAndEscaped) {
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + "data";
  const std::string html = RenderHtml("T <1>", "s", Sections(), {{"rates.png", png}});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<title>T &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<h2>Outcomes &lt;all&gt;</h2>"), std::string::npos);
  EXPECT_NE(html.find("<p>a &amp; b</p>"), std::string::npos);
  EXPECT_NE(html.find("src=\"data:image/png;base64,iVBORw0KGgpkYXRh\""), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);  // nothing to fetch
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("missing.png"), std::string::npos);
}

TEST(Render, RateText) {
  EXPECT_EQ(RateText(Wilson(0, 0)), "-");
  EXPECT_EQ(RateText(Wilson(81, 263)), "30.8 % (25.5-36.6)");
}

}  // namespace
}  // namespace bipednav::report
