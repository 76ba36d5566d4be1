// Jump gate for LOAM fixes. In feature-poor scenes (an open field of thin trees, no walls)
// LOAM's scan-to-map matching can snap onto a wrong correspondence and move its estimate by a
// metre in one sweep while the robot walked 5 cm (measured: a forest run went from 0.1 m to
// 1.2 m of error between two sweeps and never recovered). A walking robot's dead reckoning over
// one 0.1 s sweep is far better than that, so a fix farther than max_xy (or max_yaw) from the
// dead-reckoned prediction is rejected, and the gate re-anchors LOAM's frame on the prediction:
// later fixes are used as LOAM's *motion* since the jump, continued from where the navigator
// believed the robot was. Normal fixes sit within a few centimetres of the prediction (gait
// sway, filter lag), an order of magnitude under the default gates.
//
//   anchor: planar transform (x, y, yaw) taking LOAM's odometry frame to the navigator's;
//   Check(fix, predicted): corrected = anchor · fix; if |corrected − predicted| > gate:
//     anchor ← predicted₂D · fix₂D⁻¹ (so anchor · fix = predicted in the plane), reject.
// Frames: odometry frame, metres, radians. Height, roll and pitch of the fix are kept.
#pragma once

#include <Eigen/Geometry>
#include <optional>

namespace bipednav::nav {

class LoamFixGate {
 public:
  /// max_xy in metres and max_yaw in radians; a value <= 0 disables that test.
  LoamFixGate(double max_xy, double max_yaw) : max_xy_(max_xy), max_yaw_(max_yaw) {}

  /// The fix in the navigator's frame, or nullopt when it jumped (the gate then re-anchors).
  std::optional<Eigen::Isometry3d> Check(const Eigen::Isometry3d& loam_fix, const Eigen::Isometry3d& predicted);

  int rejected() const { return rejected_; }
  const Eigen::Isometry3d& anchor() const { return anchor_; }

 private:
  double max_xy_;
  double max_yaw_;
  Eigen::Isometry3d anchor_ = Eigen::Isometry3d::Identity();
  int rejected_ = 0;
};

}  // namespace bipednav::nav
