// `bipednav run --card F.png`: one image summing up a run — the route walked over the final
// global map, and time plots of commanded and measured speed, clearance to the nearest
// obstacle, localisation error, executive state and per-stage compute time.
//
// The C++ side only collects: RunCard is a message sink (sim/record/message_sink.hpp) fed by the
// run's recorder (sim/run_record), so the card plots exactly what --record and Foxglove show:
// /nav/status (20 Hz), both poses, the global map and the scene's obstacles (the last of each is
// kept) and the log. At the end it writes them with the scenario's geometry and the metrics as
// one JSON file next to the card, runs tools/card/run_card.py from the data folder (tools/cli/data_dir.hpp) with Debian's
// python3-matplotlib, and moves the image into place (temp file + rename, so a failed card never
// leaves half a file or clobbers an older one). Read-only: the card changes no metric.
//
// Python: $BIPEDNAV_PYTHON if set, else /usr/bin/python3 (Debian's, where python3-matplotlib
// lives) if present, else python3 on PATH. Create() checks that the script exists and matplotlib
// imports, so a bad --card fails before the run starts; the card's path itself is checked with
// every other output path (CheckOutputPath, tools/cli/output_paths.hpp, from run_command.cpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/metrics/run_metrics.hpp"
#include "sim/record/message_sink.hpp"
#include "sim/scenario/scenario.hpp"

namespace bipednav::cli {

class RunCard final : public sim::record::MessageSink {
 public:
  static Result<std::unique_ptr<RunCard>> Create(const std::string& path, const sim::Scenario& scenario);

  bool Wants(std::size_t channel) const override;
  void Publish(std::size_t channel, std::uint64_t time_ns, const std::string& payload) override;

  /// Writes the data, runs the plotting script and moves the card into place.
  Result<bool> Write(const sim::RunMetrics& metrics);

  const std::string& path() const { return path_; }

 private:
  RunCard(std::string path, std::string python, std::string script, const sim::Scenario& scenario)
      : path_(std::move(path)), python_(std::move(python)), script_(std::move(script)), scenario_(scenario) {}

  std::string path_;
  std::string python_;
  std::string script_;
  sim::Scenario scenario_;
  std::vector<std::string> status_, truth_, estimate_, log_;
  std::string global_map_;
  std::string obstacles_;  // the last /scene/obstacles: where everything was at the end
};

/// The Python interpreter the card uses (see above).
std::string CardPython();

}  // namespace bipednav::cli
