// Planar (x, y) distance primitives for clearance metrics, world frame, metres.
// Shapes: a "stadium" is a segment [a, b] swept by a radius (a circle when a == b); obstacles
// are circles or oriented rectangles (centre, half sizes, yaw). Distances are between the shapes'
// boundaries and clamp at 0 when they overlap.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/common/segment_distance.hpp"  // PointSegmentDistance

namespace bipednav::sim {

struct Stadium {
  Eigen::Vector2d a, b;
  double radius = 0.0;
};

struct OrientedRect {
  Eigen::Vector2d center;
  Eigen::Vector2d half_size;
  double yaw = 0.0;
};

double StadiumCircleDistance(const Stadium& s, const Eigen::Vector2d& center, double radius);
double StadiumRectDistance(const Stadium& s, const OrientedRect& rect);
double RectRectDistance(const OrientedRect& a, const OrientedRect& b);
/// The four corners of a rectangle, counter-clockwise.
std::vector<Eigen::Vector2d> Corners(const OrientedRect& r);

}  // namespace bipednav::sim
