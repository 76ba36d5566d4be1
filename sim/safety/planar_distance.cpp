#include "sim/safety/planar_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace bipednav::sim {
namespace {

// Distance from a point to an axis-aligned rectangle centred at the origin (0 inside).
double PointBoxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& h) {
  const Eigen::Vector2d d(std::max(std::abs(p.x()) - h.x(), 0.0), std::max(std::abs(p.y()) - h.y(), 0.0));
  return d.norm();
}

bool SegmentsIntersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                       const Eigen::Vector2d& q2) {
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(p2 - p1, q1 - p1), d2 = cross(p2 - p1, q2 - p1);
  const double d3 = cross(q2 - q1, p1 - q1), d4 = cross(q2 - q1, p2 - q1);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

}  // namespace

double StadiumCircleDistance(const Stadium& s, const Eigen::Vector2d& center, double radius) {
  return std::max(0.0, PointSegmentDistance(center, s.a, s.b) - radius - s.radius);
}

double StadiumRectDistance(const Stadium& s, const OrientedRect& r) {
  // Work in the rectangle's frame.
  const double c = std::cos(r.yaw), sn = std::sin(r.yaw);
  auto local = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - r.center;
    return Eigen::Vector2d(c * d.x() + sn * d.y(), -sn * d.x() + c * d.y());
  };
  const Eigen::Vector2d a = local(s.a), b = local(s.b);
  const Eigen::Vector2d& h = r.half_size;
  const Eigen::Vector2d corners[4] = {{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}};
  double d = std::min(PointBoxDistance(a, h), PointBoxDistance(b, h));
  for (int i = 0; i < 4; ++i) {
    if (SegmentsIntersect(a, b, corners[i], corners[(i + 1) % 4])) return 0.0;
    d = std::min(d, PointSegmentDistance(corners[i], a, b));
  }
  return std::max(0.0, d - s.radius);
}

std::vector<Eigen::Vector2d> Corners(const OrientedRect& r) {
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  std::vector<Eigen::Vector2d> out;
  for (const auto& [sx, sy] : {std::pair{-1.0, -1.0}, std::pair{1.0, -1.0}, std::pair{1.0, 1.0}, std::pair{-1.0, 1.0}}) {
    const double x = sx * r.half_size.x(), y = sy * r.half_size.y();
    out.emplace_back(r.center.x() + c * x - s * y, r.center.y() + s * x + c * y);
  }
  return out;
}

double RectRectDistance(const OrientedRect& a, const OrientedRect& b) {
  // Convex polygons: the distance is reached between an edge of one and the other polygon.
  const std::vector<Eigen::Vector2d> ca = Corners(a), cb = Corners(b);
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    d = std::min(d, StadiumRectDistance(Stadium{ca[i], ca[(i + 1) % 4], 0.0}, b));
    d = std::min(d, StadiumRectDistance(Stadium{cb[i], cb[(i + 1) % 4], 0.0}, a));
  }
  return d;
}

}  // namespace bipednav::sim
