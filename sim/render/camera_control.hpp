// Cameras for the rendered video and figures, expressed as MuJoCo free cameras (mjvCamera with
// type mjCAMERA_FREE: lookat point, distance, azimuth, elevation).
//
// Frame: world (x forward, y left, z up). MuJoCo's free-camera convention: the viewing direction
// is (cos el·cos az, cos el·sin az, sin el) with az/el in DEGREES; the eye sits at
// lookat − distance · direction. Vertical field of view is m->vis.global.fovy.
//
// - ChaseCamera (chase_camera.hpp): follows the robot from behind, keeping its line of sight.
// - TopDownView(): a fixed view straight down (elevation −90°) framing given world bounds, with +x
//   to the right and +y up in the image (azimuth 90°), as in the paper's figure strips.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

#include "nav/common/result.hpp"

namespace bipednav::sim::render {

/// Degrees per radian: MuJoCo's camera angles are in degrees, ours in radians.
inline constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// Free-camera parameters (MuJoCo convention, see above).
struct CameraView {
  Eigen::Vector3d lookat = Eigen::Vector3d::Zero();  // m, world
  double distance = 5.0;                             // m, eye to lookat
  double azimuth_deg = 90.0;
  double elevation_deg = -45.0;

  /// The equivalent mjvCamera (mjCAMERA_FREE).
  mjvCamera ToMjvCamera() const;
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
