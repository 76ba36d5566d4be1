// FigureRecorder: the `--figure FILE.png --figure-times t1,t2,…` pipeline — top-down snapshots
// of the world with the navigation overlay at the requested sim times, tiled into one PNG
// (paper figure-strip style) with a scale bar in every panel and a legend band under the strip.
//
// Use from the run loop, after each physics step:
//   if (figure->SnapshotDue(d->time)) figure->Capture(*d, overlay);
//   … at the end: figure->Finish(*d, overlay, route);  // renders every panel, writes the PNG
// Framing: every panel shows the same world rectangle, `bounds` (the scenario's start, goals,
// obstacles with the paths of moving ones, walls) grown by the route walked given to Finish()
// and by `margin_m`, so the whole scenario and the whole route are in every panel. Captures keep
// a copy of the simulation state and overlay; rendering happens in Finish(), when the route is
// known. The panel's size follows the framed world's aspect ratio (figure_layout.hpp); bands at
// the top (time label) and bottom (scale bar) are kept clear of the world.
// Each panel gets a "t = …" label (top left) unless the caller passes its own text. If the run
// ended before some requested times, Finish() adds ONE panel of the final state for the first
// missed time (labelled with the actual end time), so the strip always shows the outcome; with no
// times at all, the strip is just the final state. Rendering only reads the simulation.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/render/camera_control.hpp"
#include "sim/render/figure_decor.hpp"
#include "sim/render/figure_layout.hpp"
#include "sim/render/figure_strip.hpp"
#include "sim/render/frame_clock.hpp"
#include "sim/render/offscreen_renderer.hpp"

namespace bipednav::sim::render {

struct FigureRecorderConfig {
  std::string path;             // output .png, required
  std::vector<double> times_s;  // snapshot sim times (s), >= 0; sorted internally
  WorldBounds bounds;           // world rectangle every panel shows (m), see above
  double margin_m = 0.3;        // m around the bounds
  PanelSizing panel;            // panel size from the framed world's aspect ratio
  // Narrow vertical field of view (deg): the camera sits far above, so the view is close to
  // orthographic and tall obstacles barely lean (MuJoCo 2.2.2 has no orthographic camera): at
  // 1 deg a 1.5 m wall's top shifts at most 1.5 tan(0.5 deg) = 1.3 cm at the image's top and
  // bottom edges, and 4 times that at the sides of the widest (4:1) panel. (At 4 deg the walls'
  // unlit inner faces showed as black bands, like global-map cells.) Used unless
  // render.fovy_deg is set.
  double fovy_deg = 1.0;
  bool scale_bar = true;
  std::vector<LegendEntry> legend;  // the legend band's entries; empty: no legend
  double strip_aspect = 2.5;        // with strip.columns == 0: panels per row for this shape
  FigureStripConfig strip;          // tiling
  RendererConfig render;            // width/height are taken from the panel size
};

class FigureRecorder {
 public:
  static Result<std::unique_ptr<FigureRecorder>> Create(const mjModel& model,
                                                        const FigureRecorderConfig& config);
  ~FigureRecorder();

  bool SnapshotDue(double sim_time_s) const;
  /// Keeps one panel per requested time reached by data.time and not yet taken (labelled with
  /// the requested time; equal times share a panel). Returns the number of panels added.
  Result<int> Capture(const mjData& data, const OverlayScene& overlay = {},
                      const TextOverlay& text = {});
  /// Adds the final-state panel if needed (see above), frames `bounds` plus `route` (world xy,
  /// m), renders every panel and writes the PNG. Idempotent.
  Result<bool> Finish(const mjData& final_data, const OverlayScene& overlay = {},
                      const std::vector<Eigen::Vector2d>& route = {}, const TextOverlay& text = {});

  int panels() const { return static_cast<int>(pending_.size()); }
  int panel_width() const { return renderer_->width(); }
  int panel_height() const { return renderer_->height(); }
  /// Pixel rows at the top and bottom of each panel kept clear of the world.
  int top_band_px() const { return top_px_; }
  int bottom_band_px() const { return bottom_px_; }
  /// The camera of every panel (valid after Finish()).
  const CameraView& view() const { return view_; }
  OffscreenRenderer& renderer() { return *renderer_; }

 private:
  struct Pending {
    mjData* data = nullptr;  // owned copy of the state at the snapshot
    OverlayScene overlay;
    TextOverlay text;
  };
  FigureRecorder(const FigureRecorderConfig& config, SnapshotSchedule schedule)
      : config_(config), schedule_(std::move(schedule)) {}
  Result<bool> Keep(const mjData& data, double label_time, const OverlayScene& overlay,
                    const TextOverlay& text);
  Result<bool> RenderAndWrite(const std::vector<Eigen::Vector2d>& route);
  Result<RgbImage> LegendBand(int columns);

  FigureRecorderConfig config_;
  SnapshotSchedule schedule_;
  CameraView view_;
  int top_px_ = 0;
  int bottom_px_ = 0;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::vector<Pending> pending_;
  bool finished_ = false;
};

}  // namespace bipednav::sim::render
