#include "bench/closed_loop/report_table.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace bipednav::bench {
namespace {

double MedianOf(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string Fixed(double x, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

std::string Header(const std::string& first, const std::vector<std::string>& columns) {
  std::string h = "| " + first + " |", rule = "|---|";
  for (const std::string& c : columns) {
    h += " " + c + " |";
    rule += "---:|";
  }
  return h + "\n" + rule + "\n";
}

std::string Row(const std::string& name, const std::vector<std::string>& cells) {
  std::string r = "| " + name + " |";
  for (const std::string& c : cells) r += " " + c + " |";
  return r + "\n";
}

// Stages in pipeline order; any other stage a run reports follows.
const std::vector<std::string> kStageOrder = {"sensor_simulation", "filtering",      "segmentation",   "lidar_obstacles",
                                              "odometry",          "local_costmap",  "global_costmap", "global_planner",
                                              "local_planner"};

}  // namespace

RunRecord Median(const std::vector<RunRecord>& rs) {
  RunRecord m = rs.front();
  auto field = [&](auto get) {
    std::vector<double> v;
    for (const RunRecord& r : rs) v.push_back(get(r));
    return MedianOf(v);
  };
  m.sim_time_s = field([](const RunRecord& r) { return r.sim_time_s; });
  m.wall_time_s = field([](const RunRecord& r) { return r.wall_time_s; });
  m.cpu_s = field([](const RunRecord& r) { return r.cpu_s; });
  m.peak_rss_mb = field([](const RunRecord& r) { return r.peak_rss_mb; });
  for (auto& [stage, ms] : m.stage_ms) {
    ms = field([&, s = stage](const RunRecord& r) { return r.stage_ms.count(s) ? r.stage_ms.at(s) : 0.0; });
  }
  return m;
}

std::string StageTable(const std::vector<std::string>& columns, const std::vector<RunRecord>& recs) {
  std::vector<std::string> stages = kStageOrder;
  for (const RunRecord& r : recs) {
    for (const auto& kv : r.stage_ms) {
      if (std::find(stages.begin(), stages.end(), kv.first) == stages.end()) stages.push_back(kv.first);
    }
  }
  std::string out = Header("ms per sim s", columns);
  for (const std::string& s : stages) {
    std::vector<std::string> cells;
    for (const RunRecord& r : recs) cells.push_back(r.stage_ms.count(s) ? Fixed(r.stage_ms.at(s) / r.sim_time_s, 1) : "-");
    out += Row(s, cells);
  }
  std::vector<std::string> rest, total, rtf, cpu, rss, outcome;
  for (const RunRecord& r : recs) {
    double staged = 0.0;
    for (const auto& kv : r.stage_ms) staged += kv.second;
    rest.push_back(Fixed((1e3 * r.wall_time_s - staged) / r.sim_time_s, 1));
    total.push_back(Fixed(1e3 * r.wall_time_s / r.sim_time_s, 1));
    rtf.push_back(Fixed(r.real_time_factor(), 2));
    cpu.push_back(Fixed(r.cpu_s / r.sim_time_s, 3));
    rss.push_back(Fixed(r.peak_rss_mb, 0));
    outcome.push_back(r.outcome + " " + Fixed(r.sim_time_s, 1) + " s");
  }
  out += Row("rest of the loop", rest) + Row("**total wall**", total) + Row("**real-time factor**", rtf) +
         Row("CPU s per sim s", cpu) + Row("peak RSS (MB)", rss) + Row("outcome", outcome);
  return out;
}

std::string ForestTable(const std::vector<int>& counts, const std::vector<std::string>& columns,
                        const std::vector<std::vector<RunRecord>>& rows, const std::vector<std::vector<RunRecord>>& alone) {
  std::vector<std::string> heads;
  for (const std::string& c : columns) heads.push_back(c + ": sensors wall ms/step");
  for (const std::string& c : columns) heads.push_back(c + ": sensors alone, CPU ms/step");
  for (const std::string& c : columns) heads.push_back(c + ": RTF");
  std::string out = Header("trees", heads);
  auto per_step = [](const RunRecord& r) {
    const long n = r.stage_calls.count("sensor_simulation") ? r.stage_calls.at("sensor_simulation") : 0;
    return n > 0 ? r.stage_ms.at("sensor_simulation") / static_cast<double>(n) : 0.0;
  };
  auto cpu_per_step = [&](const RunRecord& r) {
    const long n = r.stage_calls.count("sensor_simulation") ? r.stage_calls.at("sensor_simulation") : 0;
    return n > 0 ? 1e3 * r.cpu_s / static_cast<double>(n) : 0.0;
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<std::string> cells;
    for (const RunRecord& r : rows[i]) cells.push_back(Fixed(per_step(r), 3));
    for (const RunRecord& r : alone[i]) cells.push_back(Fixed(cpu_per_step(r), 3));
    for (const RunRecord& r : rows[i]) cells.push_back(Fixed(r.real_time_factor(), 2) + (r.outcome == "succeeded" ? "" : " (" + r.outcome + ")"));
    out += Row(std::to_string(counts[i]), cells);
  }
  if (rows.size() > 1) {
    std::vector<std::string> ratio;
    for (std::size_t c = 0; c < columns.size(); ++c) ratio.push_back(Fixed(per_step(rows.back()[c]) / per_step(rows.front()[c]), 2) + "x");
    for (std::size_t c = 0; c < columns.size(); ++c) {
      ratio.push_back(Fixed(cpu_per_step(alone.back()[c]) / cpu_per_step(alone.front()[c]), 2) + "x");
    }
    for (std::size_t c = 0; c < columns.size(); ++c) ratio.push_back("");
    out += Row(std::to_string(counts.back()) + " / " + std::to_string(counts.front()), ratio);
  }
  return out;
}

std::string SensorRateTable(const std::vector<std::string>& columns, const std::vector<RunRecord>& defaults,
                            const std::vector<RunRecord>& natives) {
  std::string out = Header("sensor settings", columns);
  for (const auto& [name, recs] : {std::pair{"default (106x60 at 10 Hz, VLP-16)", &defaults},
                                   std::pair{"native (848x480 at 30 Hz, VLP-16)", &natives}}) {
    std::vector<std::string> rtf, cpu;
    for (const RunRecord& r : *recs) {
      rtf.push_back(Fixed(r.real_time_factor(), 2));
      cpu.push_back(Fixed(r.cpu_s / r.sim_time_s, 3));
    }
    out += Row(std::string(name) + ": **real-time factor**", rtf) + Row(std::string(name) + ": CPU s per sim s", cpu);
  }
  return out;
}

std::string ScenarioTable(const std::vector<std::string>& scenarios, const std::vector<std::string>& columns,
                          const std::vector<std::vector<RunRecord>>& rows) {
  std::string out;
  for (const bool cpu : {false, true}) {
    out += cpu ? "\nSim seconds per CPU second of the process (all threads): less sensitive to other load.\n\n" : "";
    out += Header("scenario", columns);
    std::vector<std::vector<double>> value(columns.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::vector<std::string> cells;
      for (std::size_t c = 0; c < rows[i].size(); ++c) {
        const RunRecord& r = rows[i][c];
        const double v = cpu ? (r.cpu_s > 0.0 ? r.sim_time_s / r.cpu_s : 0.0) : r.real_time_factor();
        value[c].push_back(v);
        cells.push_back(Fixed(v, 2) + (r.outcome == "succeeded" ? "" : " (" + r.outcome + ")"));
      }
      out += Row(scenarios[i], cells);
    }
    std::vector<std::string> median;
    for (const auto& v : value) median.push_back("**" + Fixed(MedianOf(v), 2) + "**");
    out += Row("**median**", median);
  }
  return out;
}

}  // namespace bipednav::bench
