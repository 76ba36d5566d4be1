// Cameras for the rendered video and figures, expressed as MuJoCo free cameras (mjvCamera with
// type mjCAMERA_FREE: lookat point, distance, azimuth, elevation).
//
// Frame: world (x forward, y left, z up). MuJoCo's free-camera convention: the viewing direction
// is (cos el·cos az, cos el·sin az, sin el) with az/el in DEGREES; the eye sits at
// lookat − distance · direction. Vertical field of view is m->vis.global.fovy.
//
// - ChaseCamera: follows a target body from behind its heading (azimuth = heading + offset),
//   looking down by `elevation_deg`; lookat point and azimuth are low-pass filtered with time
//   constant `smoothing_time_s` so walking sway does not shake the video. The first Update() snaps.
// - TopDownView(): a fixed view straight down (elevation −90°) framing given world bounds, with +x
//   to the right and +y up in the image (azimuth 90°), as in the paper's figure strips.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

#include "nav/common/result.hpp"

namespace bipednav::sim::render {

/// Free-camera parameters (MuJoCo convention, see above).
struct CameraView {
  Eigen::Vector3d lookat = Eigen::Vector3d::Zero();  // m, world
  double distance = 5.0;                             // m, eye to lookat
  double azimuth_deg = 90.0;
  double elevation_deg = -45.0;

  /// The equivalent mjvCamera (mjCAMERA_FREE).
  mjvCamera ToMjvCamera() const;
};

struct ChaseCameraConfig {
  double distance = 3.5;            // m, eye to lookat, > 0
  double elevation_deg = -25.0;     // degrees, (−90, 0]: negative looks down
  double azimuth_offset_deg = 0.0;  // degrees added to the heading; 0 = straight behind
  double lookat_height = 0.8;       // m, height of the lookat point (see below)
  double smoothing_time_s = 0.4;    // s, first-order low-pass time constant; 0 = no smoothing
};
// lookat = (target.x, target.y, lookat_height): the camera aims at a fixed height so the robot's
// vertical bobbing is not followed.

class ChaseCamera {
 public:
  static Result<ChaseCamera> Create(const ChaseCameraConfig& config);

  /// Advances the filter by dt (s, ≥ 0) towards the target position (world, m) and heading
  /// (yaw, rad) and returns the resulting view.
  CameraView Update(const Eigen::Vector3d& target_position, double heading_rad, double dt);

  const CameraView& view() const { return view_; }

 private:
  explicit ChaseCamera(const ChaseCameraConfig& config) : config_(config) {}
  ChaseCameraConfig config_;
  CameraView view_;
  bool initialised_ = false;
};

/// Axis-aligned world rectangle (m).
struct WorldBounds {
  Eigen::Vector2d min = Eigen::Vector2d(-1.0, -1.0);
  Eigen::Vector2d max = Eigen::Vector2d(1.0, 1.0);
};

/// The smallest rectangle holding `bounds` and every point of `points` (m).
WorldBounds Including(WorldBounds bounds, const std::vector<Eigen::Vector2d>& points);

/// Bands at the top and bottom of an image kept clear of the framed world (for labels and a
/// scale bar), as fractions of the image height; top + bottom < 1.
struct ImageInsets {
  double top = 0.0;
  double bottom = 0.0;
};

/// Straight-down view framing `bounds` (grown by `margin_m` on every side) at `ground_z`, for an
/// image of the given aspect ratio (width / height) and vertical field of view (degrees), inside
/// the image minus `insets`. Because the projection is perspective, "framed" holds exactly for
/// points at height ground_z (higher points appear slightly further from the image centre).
/// Visible ground height V = max(By / (1 - top - bottom), Bx / aspect) with Bx, By the grown
/// bounds' sides; distance = V / (2 tan(fovy / 2)); the lookat point sits (bottom - top) V / 2
/// below the bounds' centre so the bounds fill the band between the insets.
Result<CameraView> TopDownView(const WorldBounds& bounds, double aspect, double fovy_deg,
                               double margin_m = 0.2, double ground_z = 0.0,
                               const ImageInsets& insets = {});

}  // namespace bipednav::sim::render
