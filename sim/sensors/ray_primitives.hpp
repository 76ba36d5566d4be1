// Exact ray–primitive intersection in double precision for the geom types the sensors see
// (MuJoCo's primitives), and their bounding boxes. Used by the Embree backend's user geometry.
//
// A primitive is given by its type, MuJoCo's size triple (metres) and its pose: centre `pos`
// and row-major rotation `mat` (geom frame -> world), exactly as mjData::geom_xpos/geom_xmat.
// In the geom frame:
//   plane      z = 0, seen from +z only (as mj_ray: rays with d_z >= 0 miss); |x| <= size[0] and
//              |y| <= size[1] when those are > 0, else unbounded
//   sphere     |p| = size[0]
//   capsule    segment z in [-size[1], size[1]] swept by radius size[0]
//   ellipsoid  sum (p_i / size_i)^2 = 1
//   cylinder   x^2 + y^2 = size[0]^2, |z| <= size[1], with flat caps
//   box        |p_i| <= size_i
// IntersectPrimitive returns the smallest t >= 0 at which origin + t * direction lies on the
// surface (so from inside a closed primitive, the exit), or kNoHit: mj_ray's semantics. The
// direction need not be normalised (t is in units of |direction|). Closed forms: the ray is
// mapped into the geom frame (p = R^T (o - c), v = R^T d) and the quadric a t^2 + 2 b t + c = 0
// is solved per surface (b^2 - a c >= 0), faces by slabs. Error: floating-point rounding only
// (relative ~1e-15; < 1e-9 m for ranges up to 1 km).
#pragma once

#include <Eigen/Core>

namespace bipednav::sim {

enum class PrimitiveType { kPlane, kSphere, kCapsule, kEllipsoid, kCylinder, kBox };

struct Primitive {
  PrimitiveType type = PrimitiveType::kBox;
  double size[3] = {0.0, 0.0, 0.0};
  double pos[3] = {0.0, 0.0, 0.0};
  double mat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major, geom frame -> world
};

/// Smallest t >= 0 where the ray meets the primitive's surface, or kNoHit (-1).
double IntersectPrimitive(const Primitive& primitive, const double origin[3], const double direction[3]);

/// Whether the primitive is a cylinder whose axis is the world's z axis (its rotation is exactly
/// the identity, as for MuJoCo's default orientation): IntersectUprightCylinder applies.
bool IsUprightCylinder(const Primitive& primitive);
/// IntersectPrimitive for an upright cylinder (IsUprightCylinder), bit for bit, without the
/// rotation into the geom frame (multiplying by an identity is exact, so skipping it is too).
double IntersectUprightCylinder(const Primitive& primitive, const double origin[3], const double direction[3]);

/// Half extents (m) of the primitive's axis-aligned box in its own geom frame; an unbounded
/// plane extends `unbounded_extent` in x and y.
Eigen::Vector3d PrimitiveHalfExtents(PrimitiveType type, const double size[3], double unbounded_extent);

/// World-frame axis-aligned box of a primitive with half extents `half` (geom frame), centre
/// `pos` and row-major rotation `mat`: centre +- |R| half.
void PrimitiveWorldBox(const Eigen::Vector3d& half, const double pos[3], const double mat[9], Eigen::Vector3d& lower,
                       Eigen::Vector3d& upper);

}  // namespace bipednav::sim
