#include "sim/render/figure_recorder.hpp"

#include <cstdio>
#include <utility>

#include "sim/render/png_io.hpp"

namespace bipednav::sim::render {

Result<std::unique_ptr<FigureRecorder>> FigureRecorder::Create(const mjModel& model,
                                                               const FigureRecorderConfig& config) {
  if (config.path.empty()) return MakeError("FigureRecorder: path is empty");
  if (config.panel_width <= 0 || config.panel_height <= 0) {
    return MakeError("FigureRecorder: panel size must be positive");
  }
  Result<SnapshotSchedule> schedule = SnapshotSchedule::Create(config.times_s);
  if (!schedule.ok()) return MakeError("FigureRecorder: " + schedule.error());
  std::unique_ptr<FigureRecorder> rec(new FigureRecorder(config, std::move(schedule).value()));
  RendererConfig render = config.render;
  render.width = config.panel_width;
  render.height = config.panel_height;
  if (render.fovy_deg <= 0.0) render.fovy_deg = config.fovy_deg;
  Result<std::unique_ptr<OffscreenRenderer>> renderer = OffscreenRenderer::Create(model, render);
  if (!renderer.ok()) return MakeError("FigureRecorder: " + renderer.error());
  rec->renderer_ = std::move(renderer).value();
  Result<CameraView> view = TopDownView(config.bounds, rec->renderer_->aspect(),
                                        rec->renderer_->fovy_deg(), config.margin_m);
  if (!view.ok()) return MakeError("FigureRecorder: " + view.error());
  rec->view_ = view.value();
  return Result<std::unique_ptr<FigureRecorder>>(std::move(rec));
}

bool FigureRecorder::SnapshotDue(double sim_time_s) const {
  return sim_time_s + 1e-9 >= schedule_.next_time();
}

Result<bool> FigureRecorder::AddPanel(const mjData& data, double label_time,
                                      const OverlayScene& overlay, const TextOverlay& text) {
  TextOverlay label = text;
  if (label.empty()) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.1f s", label_time);
    label.lines = {{"t", buf}};
  }
  Result<const RgbImage*> image = renderer_->Render(data, view_, overlay, label);
  if (!image.ok()) return MakeError("FigureRecorder: " + image.error());
  panels_.push_back(*image.value());
  return true;
}

Result<int> FigureRecorder::Capture(const mjData& data, const OverlayScene& overlay,
                                    const TextOverlay& text) {
  int added = 0;
  while (!finished_ && SnapshotDue(data.time)) {
    // Label with the requested time; equal requested times share one panel.
    const double requested = schedule_.next_time();
    schedule_.Take(requested);
    Result<bool> ok = AddPanel(data, requested, overlay, text);
    if (!ok.ok()) return MakeError(ok.error());
    ++added;
  }
  return added;
}

Result<bool> FigureRecorder::Finish(const mjData& final_data, const OverlayScene& overlay,
                                    const TextOverlay& text) {
  if (finished_) return true;
  finished_ = true;
  if (!schedule_.done() || panels_.empty()) {
    Result<bool> added = AddPanel(final_data, final_data.time, overlay, text);
    if (!added.ok()) return added;
  }
  Result<bool> written = WriteFigureStrip(config_.path, panels_, config_.strip);
  if (!written.ok()) return MakeError("FigureRecorder: " + written.error());
  return true;
}

}  // namespace bipednav::sim::render
