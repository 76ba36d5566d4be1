// A route polyline resampled at a fixed step, with arc lengths and unit tangents: what the
// passing rules that shift a route sideways (head_on_offset, bounded_crossing) walk along.
// World (odometry) frame; metres.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace bipednav::planning {

/// The left normal of a unit tangent (+90°).
inline Eigen::Vector2d LeftNormal(const Eigen::Vector2d& t) { return Eigen::Vector2d(-t.y(), t.x()); }

struct RouteSamples {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> s;                 // m from route[0]
  std::vector<Eigen::Vector2d> tangent;  // unit, of the segment the sample lies on

  /// Every `step` m along each segment (its first vertex kept), up to `length` m (the last
  /// vertex too when the route is shorter). Zero-length segments are skipped.
  static RouteSamples Of(const std::vector<Eigen::Vector2d>& route, double step,
                         double length = std::numeric_limits<double>::infinity()) {
    RouteSamples out;
    double s0 = 0.0;
    for (std::size_t k = 0; k + 1 < route.size() && s0 <= length; ++k) {
      const Eigen::Vector2d a = route[k], b = route[k + 1];
      const double len = (b - a).norm();
      if (len < 1e-9) continue;
      const Eigen::Vector2d t = (b - a) / len;
      for (double u = 0.0; u < len - 1e-9 && s0 + u <= length; u += step) {
        out.points.push_back(a + u * t);
        out.s.push_back(s0 + u);
        out.tangent.push_back(t);
      }
      s0 += len;
    }
    if (!route.empty() && s0 <= length) {
      out.points.push_back(route.back());
      out.s.push_back(s0);
      out.tangent.push_back(out.tangent.empty() ? Eigen::Vector2d::UnitX() : out.tangent.back());
    }
    return out;
  }
};

}  // namespace bipednav::planning
