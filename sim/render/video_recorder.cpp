#include "sim/render/video_recorder.hpp"

#include <cmath>
#include <utility>

#include "sim/render/ray_clearance.hpp"

namespace bipednav::sim::render {

Result<std::unique_ptr<VideoRecorder>> VideoRecorder::Create(const mjModel& model,
                                                             const VideoRecorderConfig& config) {
  Result<FrameClock> clock = FrameClock::Create(config.fps);
  if (!clock.ok()) return MakeError("VideoRecorder: " + clock.error());
  Result<ChaseCamera> chase = ChaseCamera::Create(config.chase);
  if (!chase.ok()) return MakeError("VideoRecorder: " + chase.error());
  std::unique_ptr<VideoRecorder> rec(
      new VideoRecorder(config, clock.value(), std::move(chase).value()));
  if (!config.target_body.empty()) {
    rec->target_body_id_ = mj_name2id(&model, mjOBJ_BODY, config.target_body.c_str());
    if (rec->target_body_id_ < 0) {
      return MakeError("VideoRecorder: no body named \"" + config.target_body + "\" to follow");
    }
  }
  RendererConfig render = config.render;
  render.width = config.width;
  render.height = config.height;
  VideoEncoderConfig encoder = config.encoder;
  encoder.path = config.path;
  encoder.width = config.width;
  encoder.height = config.height;
  encoder.fps = config.fps;
  // Validate the cheap parts before creating GL contexts and the output file.
  if (config.camera == CameraMode::kTopDown) {
    Result<CameraView> view = TopDownView(
        config.top_down_bounds, static_cast<double>(config.width) / std::max(1, config.height),
        model.vis.global.fovy, config.top_down_margin_m);
    if (!view.ok()) return MakeError("VideoRecorder: " + view.error());
  }
  Result<std::unique_ptr<OffscreenRenderer>> renderer = OffscreenRenderer::Create(model, render);
  if (!renderer.ok()) return MakeError("VideoRecorder: " + renderer.error());
  rec->renderer_ = std::move(renderer).value();
  if (config.camera == CameraMode::kTopDown) {  // with the renderer's field of view
    rec->top_down_ = TopDownView(config.top_down_bounds, rec->renderer_->aspect(),
                                 rec->renderer_->fovy_deg(), config.top_down_margin_m)
                         .value();
  }
  Result<std::unique_ptr<VideoEncoder>> enc = VideoEncoder::Create(encoder);
  if (!enc.ok()) return MakeError("VideoRecorder: " + enc.error());
  rec->encoder_ = std::move(enc).value();
  return Result<std::unique_ptr<VideoRecorder>>(std::move(rec));
}

bool VideoRecorder::FrameDue(double sim_time_s) const {
  return sim_time_s + 1e-9 >= clock_.next_time();
}

CameraView VideoRecorder::ViewFor(const mjData& data,
                                  const std::optional<Eigen::Isometry3d>& target) {
  if (config_.camera == CameraMode::kTopDown) return top_down_;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double heading = 0.0;
  if (target) {
    position = target->translation();
    const Eigen::Vector3d x_axis = target->linear().col(0);
    heading = std::atan2(x_axis.y(), x_axis.x());
  } else if (target_body_id_ >= 0) {
    const mjtNum* p = data.xpos + 3 * target_body_id_;
    const mjtNum* r = data.xmat + 9 * target_body_id_;  // row-major; column 0 = body x axis
    position = Eigen::Vector3d(p[0], p[1], p[2]);
    heading = std::atan2(r[3], r[0]);
  } else {
    return chase_.view();  // nothing to follow: keep the last view
  }
  const double dt = last_capture_time_ ? data.time - *last_capture_time_ : 0.0;
  if (!config_.keep_line_of_sight) return chase_.Update(position, heading, dt);
  // The renderer's model copy has the caller's geoms; `data` poses them.
  return chase_.Update(position, heading, dt, RayCastClearance(&renderer_->model(), &data));
}

Result<int> VideoRecorder::Capture(const mjData& data, const OverlayScene& overlay,
                                   const TextOverlay& text,
                                   const std::optional<Eigen::Isometry3d>& target) {
  if (!FrameDue(data.time)) return 0;
  const CameraView view = ViewFor(data, target);
  last_capture_time_ = data.time;
  Result<const RgbImage*> image = renderer_->Render(data, view, overlay, text);
  if (!image.ok()) return MakeError(image.error());
  const int due = clock_.Take(data.time + 1e-9);
  for (int k = 0; k < due; ++k) {
    Result<bool> pushed = encoder_->PushFrame(*image.value());
    if (!pushed.ok()) return MakeError(pushed.error());
  }
  return due;
}

}  // namespace bipednav::sim::render
