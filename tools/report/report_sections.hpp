// The report's content as sections of text, tables and plots, built once from a Summary and
// rendered twice: as Markdown (summary.md) and as a self-contained HTML page (index.html).
#pragma once

#include <string>
#include <vector>

#include "tools/report/summary.hpp"

namespace bipednav::report {

struct Cell {
  std::string text;
  bool code = false;  // a command: monospace
};

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<Cell>> rows;
};

struct Section {
  std::string heading;
  std::vector<std::string> paragraphs;
  std::vector<Table> tables;
  std::vector<std::string> plots;   // PNG names under REPORT/plots/, shown when they exist
  std::vector<std::string> captions;  // one per plot
};

/// The sections; `sweep_dir` and `against_dir` are the folders as the user gave them (commands
/// are joined to them).
std::vector<Section> ReportSections(const Summary& summary, const std::string& sweep_dir);

/// "78.3 % (66.4-86.9)": a rate and its Wilson 95 % interval.
std::string RateText(const Proportion& p);

/// The PNG of the i-th worst run's world (0-based): "worst_1.png".
std::string WorstWorldPlot(std::size_t i);

}  // namespace bipednav::report
