#include "sim/render/offscreen_renderer.hpp"

#include <string>
#include <utility>

namespace bipednav::sim::render {
namespace {

bool ValidFontScale(int s) {
  return s == mjFONTSCALE_50 || s == mjFONTSCALE_100 || s == mjFONTSCALE_150 ||
         s == mjFONTSCALE_200 || s == mjFONTSCALE_250 || s == mjFONTSCALE_300;
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(const RendererConfig& config, OsmesaContext context)
    : config_(config), context_(std::move(context)) {
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&gl_);
  mjv_defaultOption(&option_);
}

Result<std::unique_ptr<OffscreenRenderer>> OffscreenRenderer::Create(const mjModel& model,
                                                                     const RendererConfig& config) {
  if (config.width <= 0 || config.height <= 0) {
    return MakeError("OffscreenRenderer: width and height must be positive");
  }
  if (!ValidFontScale(config.font_scale)) {
    return MakeError("OffscreenRenderer: font_scale must be one of 50, 100, 150, 200, 250, 300");
  }
  if (config.fovy_deg < 0.0 || config.fovy_deg >= 180.0) {
    return MakeError("OffscreenRenderer: fovy_deg must be in (0, 180), or 0 for the model's");
  }
  if (config.max_overlay_geoms < 0 || config.quality.multisamples < 0) {
    return MakeError("OffscreenRenderer: max_overlay_geoms and multisamples must be >= 0");
  }
  Result<OsmesaContext> context = OsmesaContext::Create({config.width, config.height});
  if (!context.ok()) return MakeError(context.error());

  std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer(config, std::move(context).value()));
  r->model_ = mj_copyModel(nullptr, &model);
  if (r->model_ == nullptr) return MakeError("OffscreenRenderer: mj_copyModel failed");
  PrepareOffscreenModel(r->model_, config.width, config.height, config.quality);
  if (config.fovy_deg > 0.0) r->model_->vis.global.fovy = static_cast<float>(config.fovy_deg);
  r->scratch_ = mj_makeData(r->model_);
  if (r->scratch_ == nullptr) return MakeError("OffscreenRenderer: mj_makeData failed");

  // Model geoms, plus room for MuJoCo's own decor, plus the overlay cap.
  const int maxgeom = 2 * r->model_->ngeom + 256 + config.max_overlay_geoms;
  mjv_makeScene(r->model_, &r->scene_, maxgeom);
  r->scene_made_ = true;
  r->scene_.flags[mjRND_SHADOW] = config.quality.shadows ? 1 : 0;
  r->scene_.flags[mjRND_REFLECTION] = config.reflections ? 1 : 0;
  r->scene_.flags[mjRND_SKYBOX] = config.skybox ? 1 : 0;

  mjr_makeContext(r->model_, &r->gl_, config.font_scale);  // the OSMesa context is current
  r->gl_made_ = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &r->gl_);
  if (r->gl_.currentBuffer != mjFB_OFFSCREEN) {
    return MakeError("OffscreenRenderer: the offscreen framebuffer is not available");
  }
  if (r->gl_.offWidth < config.width || r->gl_.offHeight < config.height) {
    return MakeError("OffscreenRenderer: offscreen buffer " + std::to_string(r->gl_.offWidth) +
                     "x" + std::to_string(r->gl_.offHeight) + " is smaller than the frame");
  }
  r->option_.geomgroup[1] = config.show_collision_geoms ? 1 : 0;
  r->image_ = RgbImage(config.width, config.height);
  return Result<std::unique_ptr<OffscreenRenderer>>(std::move(r));
}

OffscreenRenderer::~OffscreenRenderer() {
  if (gl_made_) {
    context_.MakeCurrent();
    mjr_freeContext(&gl_);
  }
  if (scene_made_) mjv_freeScene(&scene_);
  if (scratch_ != nullptr) mj_deleteData(scratch_);
  if (model_ != nullptr) mj_deleteModel(model_);
}

Result<bool> OffscreenRenderer::SyncModel(const mjModel& model) {
  if (model.nbuffer != model_->nbuffer || model.ngeom != model_->ngeom ||
      model.nbody != model_->nbody) {
    return MakeError("OffscreenRenderer: SyncModel needs a model of the same sizes");
  }
  mj_copyModel(model_, &model);
  PrepareOffscreenModel(model_, config_.width, config_.height, config_.quality);
  if (config_.fovy_deg > 0.0) model_->vis.global.fovy = static_cast<float>(config_.fovy_deg);
  return true;
}

Result<const RgbImage*> OffscreenRenderer::Render(const mjData& data, const mjvCamera& camera,
                                                  const OverlayScene& overlay,
                                                  const TextOverlay& text,
                                                  const ImageDecor& decor) {
  if (data.nbuffer != scratch_->nbuffer || data.nstack != scratch_->nstack) {
    return MakeError("OffscreenRenderer: mjData does not belong to the rendered model");
  }
  if (!context_.MakeCurrent()) return MakeError("OffscreenRenderer: OSMesaMakeCurrent failed");
  mj_copyData(scratch_, model_, &data);

  mjvCamera cam = camera;
  mjv_updateScene(model_, scratch_, &option_, nullptr, &cam, mjCAT_ALL, &scene_);
  last_stats_ = AppendOverlay(overlay, config_.overlay_style, &scene_, config_.max_overlay_geoms);

  const mjrRect viewport = {0, 0, config_.width, config_.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  mjr_render(viewport, &scene_, &gl_);
  if (!text.empty()) {
    const std::string keys = text.KeyColumn();
    const std::string values = text.ValueColumn();
    mjr_overlay(mjFONT_NORMAL, text.grid_position, viewport, keys.c_str(), values.c_str(), &gl_);
  }
  if (!decor.empty()) DrawImageDecor(decor, config_.width, config_.height, gl_);
  mjr_readPixels(image_.data.data(), nullptr, viewport, &gl_);
  FlipRowsInPlace(image_.data.data(), image_.width, image_.height);
  return &image_;
}

Result<bool> OffscreenRenderer::SetClipRange(double near_m, double far_m) {
  if (!(near_m > 0.0 && far_m > near_m)) return MakeError("OffscreenRenderer: clip range needs 0 < near < far");
  // MuJoCo takes the clip planes as fractions of the model's extent.
  const double extent = model_->stat.extent > 0.0 ? model_->stat.extent : 1.0;
  model_->vis.map.znear = static_cast<float>(near_m / extent);
  model_->vis.map.zfar = static_cast<float>(far_m / extent);
  return true;
}

Result<RgbImage> OffscreenRenderer::RenderDecor(int width, int height, const Rgba& background,
                                                const ImageDecor& decor) {
  if (width <= 0 || height <= 0 || width > config_.width || height > config_.height) {
    return MakeError("OffscreenRenderer: RenderDecor size must be within the renderer's frame");
  }
  if (!context_.MakeCurrent()) return MakeError("OffscreenRenderer: OSMesaMakeCurrent failed");
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  const mjrRect viewport = {0, 0, width, height};
  mjr_rectangle(viewport, background[0], background[1], background[2], 1.0F);
  DrawImageDecor(decor, width, height, gl_);
  RgbImage out(width, height);
  mjr_readPixels(out.data.data(), nullptr, viewport, &gl_);
  FlipRowsInPlace(out.data.data(), out.width, out.height);
  return out;
}

}  // namespace bipednav::sim::render
