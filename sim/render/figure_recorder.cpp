#include "sim/render/figure_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "sim/render/png_io.hpp"

namespace bipednav::sim::render {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr Rgba kLegendBackground{1.0F, 1.0F, 1.0F, 1.0F};

Result<std::unique_ptr<OffscreenRenderer>> MakeRenderer(const mjModel& model, const FigureRecorderConfig& c,
                                                        int width, int height) {
  RendererConfig render = c.render;
  render.width = width;
  render.height = height;
  if (render.fovy_deg <= 0.0) render.fovy_deg = c.fovy_deg;
  return OffscreenRenderer::Create(model, render);
}

}  // namespace

Result<std::unique_ptr<FigureRecorder>> FigureRecorder::Create(const mjModel& model,
                                                               const FigureRecorderConfig& config) {
  if (config.path.empty()) return MakeError("FigureRecorder: path is empty");
  const WorldBounds& b = config.bounds;
  if (!(b.max.x() > b.min.x() && b.max.y() > b.min.y()) || !(config.margin_m >= 0.0)) {
    return MakeError("FigureRecorder: bounds need max > min on both axes and margin_m >= 0");
  }
  if (config.panel.min_side_px < 16 || config.panel.max_side_px < config.panel.min_side_px ||
      config.panel.area_px <= 0) {
    return MakeError("FigureRecorder: panel sizing needs 16 <= min_side_px <= max_side_px and area_px > 0");
  }
  Result<SnapshotSchedule> schedule = SnapshotSchedule::Create(config.times_s);
  if (!schedule.ok()) return MakeError("FigureRecorder: " + schedule.error());
  std::unique_ptr<FigureRecorder> rec(new FigureRecorder(config, std::move(schedule).value()));
  const PanelSize world_px = PanelSizeFor(b.max.x() - b.min.x() + 2.0 * config.margin_m,
                                          b.max.y() - b.min.y() + 2.0 * config.margin_m, config.panel);
  // The bands' heights depend on the font, known once a context exists: measure, then make the
  // renderer of the final size (world area plus bands).
  auto probe = MakeRenderer(model, config, world_px.width, world_px.height);
  if (!probe.ok()) return MakeError("FigureRecorder: " + probe.error());
  const TextMetrics metrics = (*probe)->text_metrics();
  rec->top_px_ = metrics.line_height + 16;  // mjr_overlay's one-line box at the top left
  rec->bottom_px_ = config.scale_bar ? ScaleBarHeight(metrics) + 8 : 0;
  probe.value().reset();
  auto renderer = MakeRenderer(model, config, world_px.width,
                               world_px.height + rec->top_px_ + rec->bottom_px_);
  if (!renderer.ok()) return MakeError("FigureRecorder: " + renderer.error());
  rec->renderer_ = std::move(renderer).value();
  return Result<std::unique_ptr<FigureRecorder>>(std::move(rec));
}

FigureRecorder::~FigureRecorder() {
  for (Pending& p : pending_) mj_deleteData(p.data);
}

bool FigureRecorder::SnapshotDue(double sim_time_s) const {
  return sim_time_s + 1e-9 >= schedule_.next_time();
}

Result<bool> FigureRecorder::Keep(const mjData& data, double label_time, const OverlayScene& overlay,
                                  const TextOverlay& text) {
  const mjModel& m = renderer_->model();
  Pending p;
  p.data = mj_makeData(&m);
  if (p.data == nullptr) return MakeError("FigureRecorder: mj_makeData failed");
  if (data.nbuffer != p.data->nbuffer || data.nstack != p.data->nstack) {
    mj_deleteData(p.data);
    return MakeError("FigureRecorder: mjData does not belong to the rendered model");
  }
  mj_copyData(p.data, &m, &data);
  p.overlay = overlay;
  p.text = text;
  if (p.text.empty()) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.1f s", label_time);
    p.text.lines = {{"Time", buf}};
  }
  pending_.push_back(std::move(p));
  return true;
}

Result<int> FigureRecorder::Capture(const mjData& data, const OverlayScene& overlay,
                                    const TextOverlay& text) {
  int added = 0;
  while (!finished_ && SnapshotDue(data.time)) {
    // Label with the requested time; equal requested times share one panel.
    const double requested = schedule_.next_time();
    schedule_.Take(requested);
    Result<bool> ok = Keep(data, requested, overlay, text);
    if (!ok.ok()) return MakeError(ok.error());
    ++added;
  }
  return added;
}

Result<bool> FigureRecorder::Finish(const mjData& final_data, const OverlayScene& overlay,
                                    const std::vector<Eigen::Vector2d>& route,
                                    const TextOverlay& text) {
  if (finished_) return true;
  finished_ = true;
  if (!schedule_.done() || pending_.empty()) {
    Result<bool> added = Keep(final_data, final_data.time, overlay, text);
    if (!added.ok()) return added;
  }
  return RenderAndWrite(route);
}

Result<bool> FigureRecorder::RenderAndWrite(const std::vector<Eigen::Vector2d>& route) {
  OffscreenRenderer& r = *renderer_;
  const ImageInsets insets{static_cast<double>(top_px_) / r.height(),
                           static_cast<double>(bottom_px_) / r.height()};
  Result<CameraView> view = TopDownView(Including(config_.bounds, route), r.aspect(), r.fovy_deg(),
                                        config_.margin_m, 0.0, insets);
  if (!view.ok()) return MakeError("FigureRecorder: " + view.error());
  view_ = view.value();
  // Nothing stands taller than a few metres: clip just around the ground for depth precision.
  Result<bool> clip = r.SetClipRange(std::max(0.1, view_.distance - 20.0), view_.distance + 5.0);
  if (!clip.ok()) return MakeError("FigureRecorder: " + clip.error());
  const TextMetrics metrics = r.text_metrics();
  // Ground pixels per metre: the image spans 2 d tan(fovy / 2) metres vertically at the ground.
  const double px_per_m = r.height() / (2.0 * view_.distance * std::tan(0.5 * r.fovy_deg() * kDegToRad));
  const ImageDecor decor = config_.scale_bar ? ScaleBar(px_per_m, r.width(), r.height(), metrics) : ImageDecor{};
  std::vector<RgbImage> images;
  for (const Pending& p : pending_) {
    Result<const RgbImage*> image = r.Render(*p.data, view_, p.overlay, p.text, decor);
    if (!image.ok()) return MakeError("FigureRecorder: " + image.error());
    images.push_back(*image.value());
  }
  FigureStripConfig strip = config_.strip;
  if (strip.columns == 0) {
    strip.columns = StripColumnsFor(static_cast<int>(images.size()), r.width(), r.height(), config_.strip_aspect);
  }
  Result<RgbImage> footer = LegendBand(strip.columns);
  if (!footer.ok()) return MakeError(footer.error());
  Result<bool> written = WriteFigureStrip(config_.path, images, strip, footer.value());
  if (!written.ok()) return MakeError("FigureRecorder: " + written.error());
  return true;
}

Result<RgbImage> FigureRecorder::LegendBand(int columns) {
  // The legend under the panels, one area per panel column (Legend() never lets an entry cross
  // the gap between two), each rendered on its own with the panels' renderer.
  OffscreenRenderer& r = *renderer_;
  const std::vector<LegendEntry>& entries = config_.legend;
  if (entries.empty()) return RgbImage();
  const int gap = config_.strip.gap_px;
  int height = 0;
  const std::vector<ImageDecor> areas = Legend(entries, r.width(), std::max(1, columns), r.text_metrics(), &height);
  height = std::min(height, r.height());
  const int blocks = static_cast<int>(areas.size());
  RgbImage out(blocks * r.width() + (blocks - 1) * gap, height, config_.strip.background);
  for (int k = 0; k < blocks; ++k) {
    Result<RgbImage> band = r.RenderDecor(r.width(), height, kLegendBackground, areas[static_cast<std::size_t>(k)]);
    if (!band.ok()) return MakeError("FigureRecorder: " + band.error());
    for (int y = 0; y < band->height; ++y) {
      for (int x = 0; x < band->width; ++x) out.Set(k * (r.width() + gap) + x, y, band->At(x, y));
    }
  }
  return out;
}

}  // namespace bipednav::sim::render
