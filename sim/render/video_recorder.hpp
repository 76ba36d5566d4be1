// VideoRecorder: the `--video FILE.mp4` pipeline in one object — frame timing in sim time,
// camera (chase by default, fixed top-down as an option), offscreen rendering with overlays and
// text, and MP4 encoding.
//
// Use from the run loop, after each physics step:
//   if (recorder->FrameDue(d->time)) {            // cheap: build overlays only when needed
//     OverlayScene overlay = …;  TextOverlay text = MakeStatusText(…);
//     recorder->Capture(*d, overlay, text);        // renders once, pushes every due frame
//   }
//   … recorder->Close() at the end (the destructor also closes: a failed run leaves a playable
//   file). Progress: frames_written() and next_frame_time().
//
// Frame k shows sim time k / fps (the state at the first physics step at or after it); when one
// physics step spans several frame periods the same image is pushed for each, so video time
// equals sim time. The simulation is only read (see offscreen_renderer.hpp).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>

#include "nav/common/result.hpp"
#include "sim/render/camera_control.hpp"
#include "sim/render/chase_camera.hpp"
#include "sim/render/frame_clock.hpp"
#include "sim/render/offscreen_renderer.hpp"
#include "sim/render/video_encoder.hpp"

namespace bipednav::sim::render {

enum class CameraMode { kChase, kTopDown };

struct VideoRecorderConfig {
  std::string path;  // output .mp4, required
  int width = 1280;  // px, even
  int height = 720;  // px, even
  int fps = 30;      // frames per second of SIM time
  CameraMode camera = CameraMode::kChase;
  ChaseCameraConfig chase;         // kChase: follows `target_body` or the pose given to Capture()
  // kChase: keep the robot in sight, casting rays against the world's group-0 geoms (floor,
  // walls, obstacles: what the sensors see) as chase_camera.hpp describes.
  bool keep_line_of_sight = true;
  std::string target_body;         // body name to follow; empty: use Capture()'s target argument
  WorldBounds top_down_bounds;     // kTopDown: world rectangle to frame
  double top_down_margin_m = 0.3;  // kTopDown: margin around the bounds
  RendererConfig render;           // width/height are taken from above
  VideoEncoderConfig encoder;      // path/width/height/fps are taken from above
};

class VideoRecorder {
 public:
  static Result<std::unique_ptr<VideoRecorder>> Create(const mjModel& model,
                                                       const VideoRecorderConfig& config);

  /// True when at least one frame is due at sim time t (s).
  bool FrameDue(double sim_time_s) const;

  /// Renders `data` at data.time and encodes every frame due by then; returns how many frames
  /// were pushed (0 if none was due). `target` (world pose of the robot base) overrides
  /// `target_body` for the chase camera.
  Result<int> Capture(const mjData& data, const OverlayScene& overlay = {},
                      const TextOverlay& text = {},
                      const std::optional<Eigen::Isometry3d>& target = std::nullopt);

  /// Finalises the MP4 (idempotent).
  Result<bool> Close() { return encoder_->Close(); }

  std::int64_t frames_written() const { return encoder_->frames_written(); }
  double next_frame_time() const { return clock_.next_time(); }
  const VideoEncoder& encoder() const { return *encoder_; }
  const ChaseCamera& chase_camera() const { return chase_; }
  OffscreenRenderer& renderer() { return *renderer_; }

 private:
  VideoRecorder(const VideoRecorderConfig& config, FrameClock clock, ChaseCamera chase)
      : config_(config), clock_(clock), chase_(std::move(chase)) {}
  CameraView ViewFor(const mjData& data, const std::optional<Eigen::Isometry3d>& target);

  VideoRecorderConfig config_;
  FrameClock clock_;
  ChaseCamera chase_;
  int target_body_id_ = -1;
  CameraView top_down_;
  std::optional<double> last_capture_time_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<VideoEncoder> encoder_;
};

}  // namespace bipednav::sim::render
