// FigureRecorder: the `--figure FILE.png --figure-times t1,t2,…` pipeline — top-down snapshots
// of the world with the navigation overlay at the requested sim times, tiled left to right into
// one PNG (paper figure-strip style) by Finish().
//
// Use from the run loop, after each physics step:
//   if (figure->SnapshotDue(d->time)) figure->Capture(*d, overlay);
//   … at the end: figure->Finish(*d, overlay);  // writes the PNG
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
#include "sim/render/figure_strip.hpp"
#include "sim/render/frame_clock.hpp"
#include "sim/render/offscreen_renderer.hpp"

namespace bipednav::sim::render {

struct FigureRecorderConfig {
  std::string path;             // output .png, required
  std::vector<double> times_s;  // snapshot sim times (s), >= 0; sorted internally
  int panel_width = 640;        // px
  int panel_height = 640;       // px
  WorldBounds bounds;           // world rectangle each panel frames (top-down)
  double margin_m = 0.3;        // m around the bounds
  // Narrow vertical field of view (deg): the camera sits far above, so the view is close to
  // orthographic and tall obstacles barely lean (MuJoCo 2.2.2 has no orthographic camera).
  // Used unless render.fovy_deg is set.
  double fovy_deg = 15.0;
  FigureStripConfig strip;  // tiling (one row by default)
  RendererConfig render;    // width/height are taken from the panel size
};

class FigureRecorder {
 public:
  static Result<std::unique_ptr<FigureRecorder>> Create(const mjModel& model,
                                                        const FigureRecorderConfig& config);

  bool SnapshotDue(double sim_time_s) const;
  /// Renders one panel per requested time reached by data.time and not yet taken (labelled with
  /// the requested time; equal times share a panel). Returns the number of panels added.
  Result<int> Capture(const mjData& data, const OverlayScene& overlay = {},
                      const TextOverlay& text = {});
  /// Adds the final-state panel if needed (see above) and writes the PNG. Idempotent.
  Result<bool> Finish(const mjData& final_data, const OverlayScene& overlay = {},
                      const TextOverlay& text = {});

  int panels() const { return static_cast<int>(panels_.size()); }
  OffscreenRenderer& renderer() { return *renderer_; }

 private:
  FigureRecorder(const FigureRecorderConfig& config, SnapshotSchedule schedule)
      : config_(config), schedule_(std::move(schedule)) {}
  Result<bool> AddPanel(const mjData& data, double label_time, const OverlayScene& overlay,
                        const TextOverlay& text);

  FigureRecorderConfig config_;
  SnapshotSchedule schedule_;
  CameraView view_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::vector<RgbImage> panels_;
  bool finished_ = false;
};

}  // namespace bipednav::sim::render
