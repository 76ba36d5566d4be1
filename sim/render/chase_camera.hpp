// ChaseCamera: the video's camera, following a target (the robot's base) from behind its heading
// (azimuth = heading + offset), looking down by `elevation_deg`, and never with a wall or an
// obstacle between it and the robot.
//
// Frames and conventions: world (x forward, y left, z up); MuJoCo free camera (camera_control.hpp):
// the eye sits at lookat - distance * (cos el cos az, cos el sin az, sin el), az/el in degrees.
//
// Smoothing: the lookat point and azimuth follow the target through a first-order low-pass of
// time constant `smoothing_time_s`, so walking sway does not shake the video; the first Update()
// snaps.
//
// Line of sight (when Update() is given a ClearDistance, e.g. ray casts against the world's
// group-0 geoms): each frame the camera looks for the boom it wants, trying elevations from
// `elevation_deg` up to `max_elevation_deg` (steeper, i.e. higher) in `elevation_step_deg`
// steps; a boom is free when five rays from the lookat point (to the eye and to four points
// `clearance_m` around it) reach the eye plus `clearance_m`. The first free elevation at the full
// distance wins; if none is free, the elevation whose free length is longest, moved in to that
// length (never closer than `min_distance`). Elevation and distance then approach that boom
// through a low-pass of time constant `avoid_time_s`, each at most at `max_elevation_rate_deg_s`
// and `max_distance_rate_mps`, so the camera glides in or up instead of jumping. The
// clearance makes it move before a wall is actually in the way. As a last guard, if the
// straight ray to the eye is still blocked after that, the distance is cut to just in front of
// the hit (counted in blocked_frames(); a jump, which the margin is there to avoid).
#pragma once

#include <Eigen/Core>
#include <functional>

#include "nav/common/result.hpp"
#include "sim/render/camera_control.hpp"

namespace bipednav::sim::render {

/// Distance (m) from `origin` along the unit `direction` to the first thing the camera must not
/// look through, or `max_range` when nothing is hit before it.
using ClearDistance = std::function<double(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                           double max_range)>;

struct ChaseCameraConfig {
  double distance = 3.5;            // m, eye to lookat, > 0
  double elevation_deg = -25.0;     // degrees, (−90, 0]: negative looks down
  double azimuth_offset_deg = 0.0;  // degrees added to the heading; 0 = straight behind
  double lookat_height = 0.8;       // m, height of the lookat point (see below)
  double smoothing_time_s = 0.4;    // s, first-order low-pass time constant; 0 = no smoothing
  // Line of sight (see above).
  double clearance_m = 0.35;               // m kept between the eye's boom and anything it sees
  double min_distance = 0.8;               // m, closest the camera moves in, (0, distance]
  double max_elevation_deg = -80.0;        // steepest elevation tried, [-89, elevation_deg]
  double elevation_step_deg = 5.0;         // > 0
  double avoid_time_s = 0.3;               // s, time constant of moving in/up and back out
  double max_elevation_rate_deg_s = 60.0;  // deg/s
  double max_distance_rate_mps = 3.0;      // m/s
};
// lookat = (target.x, target.y, lookat_height): the camera aims at a fixed height so the robot's
// vertical bobbing is not followed.

class ChaseCamera {
 public:
  static Result<ChaseCamera> Create(const ChaseCameraConfig& config);

  /// Advances the filters by dt (s, ≥ 0) towards the target position (world, m) and heading
  /// (yaw, rad) and returns the resulting view; with `clear`, keeps the line of sight.
  CameraView Update(const Eigen::Vector3d& target_position, double heading_rad, double dt,
                    const ClearDistance& clear = {});

  const CameraView& view() const { return view_; }
  /// The eye's world position in the current view.
  Eigen::Vector3d eye() const;
  /// Frames in which the last guard had to cut the distance (the ray to the eye was blocked).
  int blocked_frames() const { return blocked_frames_; }

 private:
  explicit ChaseCamera(const ChaseCameraConfig& config) : config_(config) {}
  struct Boom {
    double elevation_deg;
    double distance;
  };
  Boom WantedBoom(const ClearDistance& clear) const;
  double FreeLength(const ClearDistance& clear, double elevation_deg) const;

  ChaseCameraConfig config_;
  CameraView view_;
  bool initialised_ = false;
  int blocked_frames_ = 0;
};

}  // namespace bipednav::sim::render
