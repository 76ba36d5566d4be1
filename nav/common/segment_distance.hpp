// Distance from a point to a segment in the plane: the one definition the planners, the mover
// mask, the safety metrics and the overlays share. Metres, any planar frame.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace bipednav {

/// Distance from p to the segment [a, b] (to a when a = b).
inline double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace bipednav
