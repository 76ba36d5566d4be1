#include "sim/sensors/ray_primitives.hpp"

#include <algorithm>
#include <cmath>

#include "sim/sensors/ray_caster.hpp"

namespace bipednav::sim {
namespace {

constexpr double kTiny = 1e-15;  // direction components below this are parallel (mjMINVAL)

// Keeps the smaller non-negative candidate.
void Keep(double t, double& best) {
  if (t >= 0.0 && (best < 0.0 || t < best)) best = t;
}

// Roots t0 <= t1 of a t^2 + 2 b t + c = 0; false when there is no real root (or a ~ 0).
bool Roots(double a, double b, double c, double& t0, double& t1) {
  if (a < kTiny) return false;
  const double det = b * b - a * c;
  if (det < 0.0) return false;
  const double s = std::sqrt(det);
  t0 = (-b - s) / a;
  t1 = (-b + s) / a;
  return true;
}

// Only the geom frame's z axis is needed for an unbounded plane (the floor: most rays end there).
double Plane(const Primitive& g, const double* origin, const double* direction) {
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(g.mat);
  const Eigen::Map<const Eigen::Vector3d> o(origin), d(direction), c(g.pos);
  const Eigen::Vector3d oc = o - c;
  const double vz = R.col(2).dot(d);
  if (vz > -kTiny) return kNoHit;  // parallel, or looking at the back face
  const double t = -R.col(2).dot(oc) / vz;
  if (t < 0.0) return kNoHit;
  if (g.size[0] <= 0.0 && g.size[1] <= 0.0) return t;
  const double x = R.col(0).dot(oc + t * d), y = R.col(1).dot(oc + t * d);
  if ((g.size[0] > 0.0 && std::abs(x) > g.size[0]) || (g.size[1] > 0.0 && std::abs(y) > g.size[1])) return kNoHit;
  return t;
}

// Sphere of radius r centred at height zc on the z axis; only the part with z * side >= side * zc
// counts when side != 0 (capsule end caps).
void SpherePart(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double r, double zc, int side, double& best) {
  const Eigen::Vector3d q(p.x(), p.y(), p.z() - zc);
  double t0 = 0.0, t1 = 0.0;
  if (!Roots(v.squaredNorm(), q.dot(v), q.squaredNorm() - r * r, t0, t1)) return;
  for (const double t : {t0, t1}) {
    if (side == 0 || side * (q.z() + t * v.z()) >= 0.0) Keep(t, best);
  }
}

// Side of the infinite cylinder x^2 + y^2 = r^2, kept where |z| <= h.
void CylinderSide(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double r, double h, double& best) {
  double t0 = 0.0, t1 = 0.0;
  const double a = v.x() * v.x() + v.y() * v.y();
  if (!Roots(a, p.x() * v.x() + p.y() * v.y(), p.x() * p.x() + p.y() * p.y() - r * r, t0, t1)) return;
  for (const double t : {t0, t1}) {
    if (std::abs(p.z() + t * v.z()) <= h) Keep(t, best);
  }
}

double Cylinder(const double* size, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  const double r = size[0], h = size[1];
  double best = kNoHit;
  CylinderSide(p, v, r, h, best);
  if (std::abs(v.z()) > kTiny) {
    for (const double cap : {-h, h}) {
      const double t = (cap - p.z()) / v.z();
      const double x = p.x() + t * v.x(), y = p.y() + t * v.y();
      if (x * x + y * y <= r * r) Keep(t, best);
    }
  }
  return best;
}

double Capsule(const double* size, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  const double r = size[0], h = size[1];
  double best = kNoHit;
  CylinderSide(p, v, r, h, best);
  SpherePart(p, v, r, h, +1, best);
  SpherePart(p, v, r, -h, -1, best);
  return best;
}

double Ellipsoid(const double* size, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  const Eigen::Vector3d inv(1.0 / size[0], 1.0 / size[1], 1.0 / size[2]);
  const Eigen::Vector3d ps = p.cwiseProduct(inv), vs = v.cwiseProduct(inv);
  double t0 = 0.0, t1 = 0.0;
  if (!Roots(vs.squaredNorm(), ps.dot(vs), ps.squaredNorm() - 1.0, t0, t1)) return kNoHit;
  return t0 >= 0.0 ? t0 : (t1 >= 0.0 ? t1 : kNoHit);
}

// Slabs: entry = max of the near face crossings, exit = min of the far ones.
double Box(const double* size, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  double enter = -INFINITY, leave = INFINITY;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(v[i]) <= kTiny) {
      if (std::abs(p[i]) > size[i]) return kNoHit;
      continue;
    }
    double a = (-size[i] - p[i]) / v[i], b = (size[i] - p[i]) / v[i];
    if (a > b) std::swap(a, b);
    enter = std::max(enter, a);
    leave = std::min(leave, b);
  }
  if (enter > leave || leave < 0.0) return kNoHit;
  return enter >= 0.0 ? enter : leave;
}

}  // namespace

double IntersectPrimitive(const Primitive& g, const double origin[3], const double direction[3]) {
  if (g.type == PrimitiveType::kPlane) return Plane(g, origin, direction);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(g.mat);
  const Eigen::Map<const Eigen::Vector3d> o(origin), d(direction), c(g.pos);
  const Eigen::Vector3d p = R.transpose() * (o - c), v = R.transpose() * d;
  switch (g.type) {
    case PrimitiveType::kPlane: return Plane(g, origin, direction);
    case PrimitiveType::kSphere: {
      double best = kNoHit;
      SpherePart(p, v, g.size[0], 0.0, 0, best);
      return best;
    }
    case PrimitiveType::kCapsule: return Capsule(g.size, p, v);
    case PrimitiveType::kEllipsoid: return Ellipsoid(g.size, p, v);
    case PrimitiveType::kCylinder: return Cylinder(g.size, p, v);
    case PrimitiveType::kBox: return Box(g.size, p, v);
  }
  return kNoHit;
}

bool IsUprightCylinder(const Primitive& g) {
  static constexpr double kIdentity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  return g.type == PrimitiveType::kCylinder && std::equal(g.mat, g.mat + 9, kIdentity);
}

double IntersectUprightCylinder(const Primitive& g, const double origin[3], const double direction[3]) {
  const Eigen::Vector3d p(origin[0] - g.pos[0], origin[1] - g.pos[1], origin[2] - g.pos[2]);
  const Eigen::Vector3d v(direction[0], direction[1], direction[2]);
  const double r = g.size[0], h = g.size[1];
  // The two common cases answered early, with Cylinder's own arithmetic: a ray that misses the
  // infinite tube misses the caps too (they lie inside it), and a ray that enters the tube's side
  // ahead of it within the height meets nothing nearer (before entering it is outside the tube).
  const double a = v.x() * v.x() + v.y() * v.y();
  if (a >= kTiny) {
    const double b = p.x() * v.x() + p.y() * v.y(), c = p.x() * p.x() + p.y() * p.y() - r * r;
    const double det = b * b - a * c;
    if (det < 0.0) return kNoHit;
    const double t0 = (-b - std::sqrt(det)) / a;
    if (t0 >= 0.0 && std::abs(p.z() + t0 * v.z()) <= h) return t0;
  }
  return Cylinder(g.size, p, v);
}

Eigen::Vector3d PrimitiveHalfExtents(PrimitiveType type, const double size[3], double unbounded_extent) {
  switch (type) {
    case PrimitiveType::kPlane:
      return Eigen::Vector3d(size[0] > 0.0 ? size[0] : unbounded_extent, size[1] > 0.0 ? size[1] : unbounded_extent, 0.0);
    case PrimitiveType::kSphere: return Eigen::Vector3d::Constant(size[0]);
    case PrimitiveType::kCapsule: return Eigen::Vector3d(size[0], size[0], size[0] + size[1]);
    case PrimitiveType::kEllipsoid:
    case PrimitiveType::kBox: return Eigen::Vector3d(size[0], size[1], size[2]);
    case PrimitiveType::kCylinder: return Eigen::Vector3d(size[0], size[0], size[1]);
  }
  return Eigen::Vector3d::Zero();
}

void PrimitiveWorldBox(const Eigen::Vector3d& half, const double pos[3], const double mat[9], Eigen::Vector3d& lower,
                       Eigen::Vector3d& upper) {
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(mat);
  const Eigen::Vector3d extent = R.cwiseAbs() * half;
  const Eigen::Map<const Eigen::Vector3d> c(pos);
  lower = c - extent;
  upper = c + extent;
}

}  // namespace bipednav::sim
