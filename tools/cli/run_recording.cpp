#include "tools/cli/run_recording.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace bipednav::cli {
namespace {

// {"a": {"b": 1}} -> "a.b" = "1"; strings unquoted.
void Flatten(const nlohmann::json& j, const std::string& prefix, sim::record::mcap::StringMap& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) Flatten(value, prefix.empty() ? key : prefix + "." + key, out);
  } else {
    out[prefix] = j.is_string() ? j.get<std::string>() : j.dump();
  }
}

std::string BaseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

Result<std::unique_ptr<RunRecording>> RunRecording::Create(const RecordingOptions& o, const sim::Scenario& scenario,
                                                           const CommandIo& io) {
  if (o.mcap_path.empty() && !o.foxglove_port && o.card_path.empty()) return std::unique_ptr<RunRecording>();
  std::unique_ptr<RunRecording> r(new RunRecording(io));
  std::vector<sim::record::MessageSink*> sinks;
  if (!o.mcap_path.empty()) {
    sim::record::McapWriterConfig w;
    w.path = o.mcap_path;
    auto sink = sim::record::McapSink::Create(w, sim::RunChannels());
    if (!sink) return MakeError("--record: " + sink.error());
    r->mcap_ = std::move(*sink);
    r->mcap_path_ = o.mcap_path;
    std::ifstream in(scenario.source, std::ios::binary);
    if (in) {
      std::ostringstream text;
      text << in.rdbuf();
      r->mcap_->Attach(BaseName(scenario.source), "application/yaml", text.str(), 0);
    }
    sinks.push_back(r->mcap_.get());
  }
  if (o.foxglove_port) {
    sim::FoxgloveServerConfig s;
    s.bind_address = o.foxglove_bind;
    s.port = *o.foxglove_port;
    auto server = sim::FoxgloveServer::Create(s, sim::RunChannels());
    if (!server) return MakeError("--foxglove: " + server.error());
    r->server_ = std::move(*server);
    const bool v6 = o.foxglove_bind.find(':') != std::string::npos;
    io.err << "bipednav run: Foxglove WebSocket server on ws://" << (v6 ? "[" + o.foxglove_bind + "]" : o.foxglove_bind)
           << ":" << r->server_->port() << std::endl;
    sinks.push_back(r->server_.get());
  }
  if (!o.card_path.empty()) {
    auto card = RunCard::Create(o.card_path, scenario);
    if (!card) return MakeError(card.error());
    r->card_ = std::move(*card);
    sinks.push_back(r->card_.get());
  }
  sim::RunRecorderConfig rc;
  rc.lidar_every = o.lidar_every;
  auto recorder = sim::RunRecorder::Create(rc, scenario, sinks);
  if (!recorder) return MakeError(recorder.error());
  r->recorder_ = std::move(*recorder);
  return r;
}

void RunRecording::Finish(const sim::RunMetrics& metrics, double end_time) {
  const bool ok = metrics.success();
  std::string text = std::string("run ended: ") + sim::ToString(metrics.outcome);
  if (!metrics.outcome_detail.empty()) text += " (" + metrics.outcome_detail + ")";
  recorder_->Log(end_time, ok ? sim::record::LogLevel::kInfo : sim::record::LogLevel::kError, text, "run");
  if (mcap_) {
    sim::record::mcap::StringMap values;
    const std::string json = sim::ToJson(metrics);
    Flatten(nlohmann::json::parse(json), "", values);
    values["json"] = json;
    mcap_->AddMetadata("metrics", values);
    auto closed = mcap_->Close();
    if (!closed) io_.err << "bipednav run: --record " << mcap_path_ << ": " << closed.error() << "\n";
  }
  if (server_) server_->Stop();
  if (card_) {
    auto drawn = card_->Write(metrics);
    if (!drawn) io_.err << "bipednav run: " << drawn.error() << "\n";
  }
}

}  // namespace bipednav::cli
