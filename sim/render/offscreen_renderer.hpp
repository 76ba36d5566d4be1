// OffscreenRenderer: renders a MuJoCo scene headlessly (OSMesa, software GL) into an RgbImage,
// with navigation overlays (OverlayScene) and a text box (TextOverlay).
//
// Pipeline per frame: copy the caller's mjData into a private scratch mjData (mj_copyData) →
// mjv_updateScene (all categories) → AppendOverlay (extra decor geoms, capped) → mjr_setBuffer(
// mjFB_OFFSCREEN) → mjr_render → mjr_overlay(mjFONT_NORMAL) → mjr_readPixels → flip to top-down.
//
// Rendering never changes the simulation: the renderer owns a COPY of the model (mj_copyModel,
// whose visual fields it adjusts: offscreen size, samples, shadows, far plane) and reads the
// caller's mjData only through mj_copyData(const mjData*) into its own scratch data, so the
// simulation's mjModel/mjData are never written (mjv_updateScene takes a non-const mjData*, which
// is why it is given the scratch copy). The data passed to Render() must come from a model with
// the same sizes as the one given to Create() (checked: nbuffer/nstack).
//
// Speed (software rendering): shadows, reflections, skybox and multisampling are off by default;
// each costs a large share of the frame time under llvmpipe. Turn them on in RendererConfig.
//
// Threading: all calls on one thread (OSMesa contexts are bound per thread); several renderers may
// share that thread (each makes its own context current before drawing).
// Not copyable or movable (MuJoCo and GL objects hold pointers into it): held by unique_ptr.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

#include "nav/common/result.hpp"
#include "sim/render/camera_control.hpp"
#include "sim/render/image_decor.hpp"
#include "sim/render/offscreen_model.hpp"
#include "sim/render/osmesa_context.hpp"
#include "sim/render/overlay_scene.hpp"
#include "sim/render/rgb_image.hpp"
#include "sim/render/text_overlay.hpp"

namespace bipednav::sim::render {

struct RendererConfig {
  int width = 1280;                  // px, > 0
  int height = 720;                  // px, > 0
  OffscreenQuality quality;          // multisamples 0, shadows off (see offscreen_model.hpp)
  bool reflections = false;          // mjRND_REFLECTION (floor mirror pass: doubles the work)
  bool skybox = false;               // mjRND_SKYBOX
  int font_scale = mjFONTSCALE_150;  // mjtFontScale: 50, 100, 150, 200, 250 or 300
  double fovy_deg = 0.0;  // vertical field of view of free cameras (deg, (0, 180)); 0 = model's
  int max_overlay_geoms = 20000;  // cap on overlay geoms per frame (beyond: dropped, counted)
  // Geom group 1 holds the robot's collision geoms (models/digit.xml); its look comes from the
  // visual geoms of group 2, so group 1 is hidden unless asked for (e.g. to debug collisions).
  bool show_collision_geoms = false;
  OverlayStyle overlay_style;
};

class OffscreenRenderer {
 public:
  /// Copies `model`, prepares its visual settings, creates the OSMesa and MuJoCo contexts.
  static Result<std::unique_ptr<OffscreenRenderer>> Create(const mjModel& model,
                                                           const RendererConfig& config);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders one frame of `data` seen from `camera`. The returned image (width × height,
  /// top-down RGB) is owned by the renderer and overwritten by the next call.
  /// `decor` (pixel marks: scale bar, legend…) is drawn last, over the text box.
  Result<const RgbImage*> Render(const mjData& data, const mjvCamera& camera,
                                 const OverlayScene& overlay = {}, const TextOverlay& text = {},
                                 const ImageDecor& decor = {});
  Result<const RgbImage*> Render(const mjData& data, const CameraView& view,
                                 const OverlayScene& overlay = {}, const TextOverlay& text = {},
                                 const ImageDecor& decor = {}) {
    return Render(data, view.ToMjvCamera(), overlay, text, decor);
  }
  /// Only `decor` on a plain `background`, in an image of width x height px (each at most the
  /// renderer's size), e.g. a legend band under a figure strip.
  Result<RgbImage> RenderDecor(int width, int height, const Rgba& background, const ImageDecor& decor);
  /// Clip planes of free cameras (m from the eye, 0 < near < far) for the next frames; a camera
  /// far above a flat scene gets a tight range, so stacked overlay layers a few mm apart keep
  /// their depth order (depth precision falls with distance² / near).
  Result<bool> SetClipRange(double near_m, double far_m);
  /// Size of the text drawn by TextOverlay and ImageDecor.
  TextMetrics text_metrics() const { return TextMetrics::FromContext(gl_); }
  /// The renderer's copy of the model (same sizes as the one given to Create()).
  const mjModel& model() const { return *model_; }

  /// Re-copies `model` into the renderer's private copy, for simulations that change model fields
  /// that affect appearance at run time (geom_rgba, geom_pos, geom_size, body_pos, …). Static
  /// worlds never need it. Meshes and textures uploaded at Create() are not re-uploaded. Errors
  /// if `model` has other sizes than the one given to Create().
  Result<bool> SyncModel(const mjModel& model);

  int width() const { return config_.width; }
  int height() const { return config_.height; }
  double aspect() const { return static_cast<double>(config_.width) / config_.height; }
  /// Vertical field of view of free cameras (degrees; config.fovy_deg or the model's).
  double fovy_deg() const { return model_->vis.global.fovy; }
  /// Overlay geoms added/dropped in the last Render().
  const OverlayStats& last_overlay_stats() const { return last_stats_; }
  /// Visualisation options (geom groups, frames, contact points…); mjv_defaultOption initially.
  mjvOption& options() { return option_; }

 private:
  explicit OffscreenRenderer(const RendererConfig& config, OsmesaContext context);

  RendererConfig config_;
  OsmesaContext context_;
  mjModel* model_ = nullptr;   // private copy with adjusted visual settings
  mjData* scratch_ = nullptr;  // private copy of the caller's data, refreshed every frame
  mjvScene scene_;
  mjrContext gl_;
  mjvOption option_;
  bool scene_made_ = false;
  bool gl_made_ = false;
  RgbImage image_;
  OverlayStats last_stats_;
};

}  // namespace bipednav::sim::render
