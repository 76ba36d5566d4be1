// The sensor-visible geoms of a MuJoCo world (sensor_geoms.hpp) as an Embree 3 scene of user
// geometry with exact analytic intersection (ray_primitives.hpp).
//
// Layout: a root scene holding only instances. One instance (identity) points at the static
// scene: every geom welded to the world (walls, fixed obstacles), whose BVH is built once. Planes
// welded to the world (the floor) stay outside the BVH (static_planes()): their huge boxes would
// be entered by every ray, and a plane hit known up front cuts every traversal short.
// Each moving body (mocap obstacles, anything not welded to the world) gets a scene of its own
// geoms in body coordinates and an instance whose transform is the body's pose in mjData;
// Sync() updates those transforms (and enables/disables instances of bodies the world reports
// absent: obstacles before `appear` / after `vanish`) and re-commits only the root, whose BVH
// spans the instances (a handful of boxes), never the static BVH.
//
// Embree traverses in single precision; each primitive's box is padded by kBoundsPadding (m), far
// above float rounding of rays within 1 km, so no ray that meets a primitive in double precision
// is culled. The hit itself is computed in double from the caller's ray (see CastContext), so the
// range is exact up to double rounding. Embree hands a user geometry every ray that reached its
// BVH leaf, which holds several primitives: each ray is first tested against the primitive's own
// padded world box (slabs, double precision, within the best hit so far), and only rays that
// enter it pay for the exact intersection. Upright cylinders (IsUprightCylinder: tree trunks,
// posts) skip that test, since their exact test rejects a miss about as fast
// (IntersectUprightCylinder). Unbounded planes extend kPlaneExtent (m).
#pragma once

#include <embree3/rtcore.h>
#include <mujoco/mujoco.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nav/common/result.hpp"
#include "sim/sensors/ray_caster.hpp"
#include "sim/sensors/ray_primitives.hpp"

namespace bipednav::sim {

/// The smallest float >= t (t >= 0): a traversal bound that never culls a hit tying with t in
/// double precision. (The next float above a non-negative float is the next bit pattern.)
inline float RoundUpToFloat(double t) {
  float f = static_cast<float>(t);
  if (f < t) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof(bits));
    ++bits;
    std::memcpy(&f, &bits, sizeof(bits));
  }
  return f;
}

/// Whether a body takes part in the scene now (false: an absent obstacle). Empty: always.
using BodyPresence = std::function<bool(int body)>;

/// Per-call context passed through Embree to the intersection callback (first member must be the
/// Embree context). Ray ids index `rays`, `inverse_directions` (1 / direction per axis, +-1e300
/// for a zero component) and `best`; `best[id]` starts at a value just above the maximum range
/// and ends at the nearest hit (double precision).
struct CastContext {
  RTCIntersectContext embree;
  const Ray* rays = nullptr;
  const Eigen::Vector3d* inverse_directions = nullptr;
  double* best = nullptr;
};

struct EmbreeGeomSet;  // one user geometry: primitives and their boxes (embree_scene.cpp)

class EmbreeScene {
 public:
  static constexpr double kBoundsPadding = 1e-3;  // m
  static constexpr double kPlaneExtent = 1e5;     // m

  /// Fails (naming the geom) on a sensor-visible geom that is not a primitive (mesh, height field).
  /// `model` must outlive the scene.
  static Result<std::unique_ptr<EmbreeScene>> Create(const mjModel* model, BodyPresence present);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// Poses the moving bodies from `data` (after mj_kinematics); the first call builds the
  /// scenes. Throws std::runtime_error on an Embree error.
  void Sync(const mjData* data);
  /// The root scene, valid after Sync().
  RTCScene root() const { return root_; }
  /// Planes welded to the world (the floor), valid after Sync(). They are not in the BVH: a ray's
  /// nearest plane hit bounds its traversal from the start (EmbreeRayCaster casts them first).
  const std::vector<Primitive>& static_planes() const { return static_planes_; }

 private:
  struct MovingBody {
    int body = 0;
    std::unique_ptr<EmbreeGeomSet> geoms;
    RTCScene scene = nullptr;
    RTCGeometry instance = nullptr;  // owned by root_
    bool enabled = true;
    double pose[12] = {0};  // xpos (3) and row-major xmat (9) last applied
  };
  EmbreeScene(const mjModel* model, BodyPresence present);
  void Build(const mjData* data);
  RTCScene MakeScene(EmbreeGeomSet& set);
  RTCGeometry AddInstance(RTCScene child, const double pose[12]);
  void Check(const char* what) const;

  const mjModel* model_;
  BodyPresence present_;
  RTCDevice device_ = nullptr;
  RTCScene root_ = nullptr;
  RTCScene static_scene_ = nullptr;
  std::unique_ptr<EmbreeGeomSet> static_geoms_;
  std::vector<MovingBody> bodies_;
  std::vector<int> plane_geoms_;
  std::vector<Primitive> static_planes_;
  bool built_ = false;
  std::string error_;  // last Embree device error
};

}  // namespace bipednav::sim
