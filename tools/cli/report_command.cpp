// `bipednav report DIR [--against DIR2] --out REPORT`: reads a sweep's results (every shard
// merged, tools/sweep/results_file.hpp) and writes REPORT/summary.json, REPORT/summary.md and a
// self-contained REPORT/index.html (plots from DATA_DIR/tools/report/plot_report.py with
// matplotlib, embedded as base64). Exit 0; 2 no results, unpairable --against, bad usage, or the
// plots failed (summary.json and summary.md are still written; --no-plots skips them).
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "sim/reachability/scenario_route.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tools/cli/command.hpp"
#include "tools/cli/data_dir.hpp"
#include "tools/os/atomic_file.hpp"
#include "tools/os/run_capture.hpp"
#include "tools/report/plot_data.hpp"
#include "tools/report/report_render.hpp"
#include "tools/report/summary_json.hpp"
#include "tools/sweep/results_file.hpp"

namespace bipednav::cli {
namespace {

namespace fs = std::filesystem;

struct ReportOptions {
  std::string dir;
  std::string against;
  std::string out;
  bool no_plots = false;
  std::string python = "/usr/bin/python3";
};

Result<std::vector<report::RunRow>> LoadRuns(const std::string& dir, const CommandIo& io) {
  if (!fs::is_directory(dir)) return MakeError(dir + ": no such sweep folder");
  const sweep::ResultLines lines = sweep::ReadResults(dir);
  for (const std::string& w : lines.warnings) io.err << "bipednav report: warning: " << w << "\n";
  if (lines.runs.empty()) return MakeError(dir + ": no results (results.jsonl or shards/results-*.jsonl)");
  return report::ToRows(lines.runs);
}

/// Sketches of the worst runs' worlds (null where the scenario file cannot be read any more).
std::vector<nlohmann::json> WorstWorlds(const report::Summary& s, const std::string& dir) {
  std::vector<nlohmann::json> worlds;
  for (std::size_t i = 0; i < s.worst.size(); ++i) {
    const report::RunRow& r = s.worst[i];
    const fs::path file = fs::path(r.scenario_file).is_absolute() ? fs::path(r.scenario_file) : fs::path(dir) / r.scenario_file;
    auto scenario = sim::LoadScenario(file.string());
    if (!scenario) {
      worlds.push_back(nullptr);
      continue;
    }
    auto route = sim::FindScenarioRoute(*scenario);
    const std::string title = "#" + std::to_string(i + 1) + " " + r.scenario + " seed " + std::to_string(r.seed) + ": " +
                              report::ToString(r.outcome);
    worlds.push_back(report::WorldSketch(*scenario, route ? std::optional<sim::ScenarioRoute>(*route) : std::nullopt, title));
  }
  return worlds;
}

/// Runs the plot script; the PNGs it wrote, by name.
Result<std::map<std::string, std::string>> DrawPlots(const ReportOptions& o, const nlohmann::json& data) {
  auto data_dir = FindDataDir(ThisProcessDataDirInputs());
  if (!data_dir) return MakeError(data_dir.error());
  const fs::path script = data_dir->root / "tools" / "report" / "plot_report.py";
  if (!fs::is_regular_file(script)) return MakeError(script.string() + ": the plot script is missing from the data folder");
  const fs::path plots = fs::path(o.out) / "plots";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(plots, ec)) {
    if (entry.path().extension() == ".png") fs::remove(entry.path(), ec);  // no stale plots of an earlier report
  }
  const std::string data_path = (plots / "plot_data.json").string();
  if (auto written = os::WriteFileAtomically(data_path, data.dump(1) + "\n"); !written) return MakeError(written.error());
  auto run = os::RunAndCapture({o.python, script.string(), data_path, plots.string()});
  if (!run) return MakeError(run.error() + " (--python names the interpreter; Debian: apt install python3-matplotlib)");
  if (run->exit_code != 0) {
    return MakeError("the plot script failed (exit status " + std::to_string(run->exit_code) + "; Debian: apt install "
                     "python3-matplotlib, or --no-plots):\n" + run->output);
  }
  std::map<std::string, std::string> pngs;
  for (const auto& entry : fs::directory_iterator(plots, ec)) {
    if (entry.path().extension() != ".png") continue;
    auto bytes = os::ReadFile(entry.path().string());
    if (bytes) pngs[entry.path().filename().string()] = *bytes;
  }
  return pngs;
}

int RunReport(const ReportOptions& o, const CommandIo& io) {
  auto rows = LoadRuns(o.dir, io);
  if (!rows) {
    io.err << "bipednav report: " << rows.error() << "\n";
    return kExitBadInput;
  }
  nlohmann::json sweep_json = nullptr;
  if (auto text = os::ReadFile((fs::path(o.dir) / "sweep.json").string())) sweep_json = nlohmann::json::parse(*text, nullptr, false);
  report::Summary summary = report::Summarize(*rows, sweep_json.is_discarded() ? nlohmann::json(nullptr) : sweep_json);
  if (!o.against.empty()) {
    auto there = LoadRuns(o.against, io);
    if (!there) {
      io.err << "bipednav report: --against: " << there.error() << "\n";
      return kExitBadInput;
    }
    auto comparison = report::Compare(*rows, *there, o.against);
    if (!comparison) {
      io.err << "bipednav report: --against " << o.against << ": " << comparison.error() << "\n";
      return kExitBadInput;
    }
    summary.against = *comparison;
  }
  const fs::path out(o.out);
  if (auto written = os::WriteFileAtomically((out / "summary.json").string(), report::SummaryJson(summary).dump(2) + "\n"); !written) {
    io.err << "bipednav report: --out: " << written.error() << "\n";
    return kExitBadInput;
  }
  std::map<std::string, std::string> plots;
  std::string plot_error;
  if (!o.no_plots) {
    auto drawn = DrawPlots(o, report::PlotData(summary, *rows, WorstWorlds(summary, o.dir)));
    if (drawn) {
      plots = *drawn;
    } else {
      plot_error = drawn.error();
    }
  }
  const std::string title = "Sweep report: " + (summary.name.empty() ? fs::path(o.dir).filename().string() : summary.name);
  const std::string subtitle = summary.description;
  const std::vector<report::Section> sections = report::ReportSections(summary, o.dir);
  const std::string md = report::RenderMarkdown(title, subtitle, sections, plots);
  const std::string html = report::RenderHtml(title, subtitle, sections, plots);
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"summary.md", md}, {"index.html", html}}) {
    if (auto written = os::WriteFileAtomically((out / name).string(), text); !written) {
      io.err << "bipednav report: --out: " << written.error() << "\n";
      return kExitBadInput;
    }
  }
  io.out << "bipednav report: " << summary.all.runs << " runs (" << summary.all.succeeded << " succeeded): "
         << (out / "index.html").string() << ", " << (out / "summary.md").string() << ", "
         << (out / "summary.json").string() << "\n";
  if (!plot_error.empty()) {
    io.err << "bipednav report: no plots: " << plot_error << "\n";
    return kExitBadInput;
  }
  return kExitSuccess;
}

}  // namespace

Command AddReportCommand(CLI::App& parent, const CommandIo& io) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* app = parent.add_subcommand(
      "report", "Summarise a sweep (every shard merged): success, collision and timeout rates with Wilson 95 % "
                "intervals per family, difficulty and parameter set, BARN-style score, distributions, worst runs; "
                "--against compares two sweeps run by run");
  app->add_option("DIR", o->dir, "The sweep folder (bipednav sweep --out DIR)")->required()->type_name("");
  app->add_option("--against", o->against, "A second sweep folder: runs paired by scenario and seed, per-family "
                                           "differences with McNemar's exact test on success")->type_name("DIR2");
  app->add_option("--out", o->out, "Report folder: summary.md, index.html (self-contained), summary.json, plots/")
      ->required()->type_name("REPORT");
  app->add_flag("--no-plots", o->no_plots, "Skip the matplotlib plots (index.html and summary.md without images)");
  app->add_option("--python", o->python, "Python interpreter with matplotlib for the plots (default /usr/bin/python3, "
                                         "where Debian's python3-matplotlib is)")->type_name("PROGRAM");
  app->footer(DescribeDataDirLookup() + "\nExit status: 0 written; 2 no results, unpairable --against, bad usage, or "
              "the plots failed (the summaries are still written).");
  return Command{app, [o, io]() { return RunReport(*o, io); }};
}

}  // namespace bipednav::cli
