// `bipednav run --record RUN.mcap`, `--foxglove [PORT]` and `--card F.png`: the sinks a run
// publishes to (an MCAP file, a live Foxglove WebSocket server, the run card's collector) and
// the recorder feeding them from each step (sim/run_record). The MCAP file gets the scenario
// file as an attachment at the start and the run's metrics as metadata ("metrics") at the end;
// the card is drawn at the end (run_card.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "sim/foxglove_ws/foxglove_server.hpp"
#include "sim/metrics/run_metrics.hpp"
#include "sim/record/mcap_sink.hpp"
#include "sim/run_record/run_recorder.hpp"
#include "tools/cli/command.hpp"
#include "tools/cli/run_card.hpp"

namespace bipednav::cli {

struct RecordingOptions {
  std::string mcap_path;                        // --record; empty: no recording
  int lidar_every = 5;                          // --record-lidar-every
  std::optional<std::uint16_t> foxglove_port;   // --foxglove [PORT]; 0: any free port
  std::string foxglove_bind = "127.0.0.1";      // --foxglove-bind
  std::string card_path;                        // --card; empty: no run card
};

class RunRecording {
 public:
  /// Null when none of --record, --foxglove and --card was asked for.
  static Result<std::unique_ptr<RunRecording>> Create(const RecordingOptions& options, const sim::Scenario& scenario,
                                                      const CommandIo& io);
  void OnStep(const sim::StepView& view) { recorder_->OnStep(view); }
  /// Logs the outcome, adds the metrics as metadata, closes the file, stops the server and draws
  /// the card; problems go to stderr.
  void Finish(const sim::RunMetrics& metrics, double end_time);

 private:
  explicit RunRecording(const CommandIo& io) : io_(io) {}

  CommandIo io_;
  std::string mcap_path_;
  std::unique_ptr<sim::record::McapSink> mcap_;
  std::unique_ptr<sim::FoxgloveServer> server_;
  std::unique_ptr<RunCard> card_;
  std::unique_ptr<sim::RunRecorder> recorder_;
};

}  // namespace bipednav::cli
