#include "sim/sensors/embree_scene.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "sim/sensors/sensor_geoms.hpp"

namespace bipednav::sim {

struct EmbreeGeomSet {
  std::vector<int> geoms;             // MuJoCo geom ids
  std::vector<Primitive> primitives;  // world poses, as in mjData (the intersection's input)
  std::vector<RTCBounds> bounds;      // padded, in the frame of the set's scene (the BVH's)
  std::vector<Eigen::Vector3d> lower, upper;  // padded world boxes (the callback's first test)
  std::vector<Eigen::Vector3d> half_extents;  // in each geom's own frame
  std::vector<char> upright;                  // IsUprightCylinder, per primitive, as placed
  void PlaceInWorld(std::size_t i) {
    upright[i] = IsUprightCylinder(primitives[i]);
    PrimitiveWorldBox(half_extents[i], primitives[i].pos, primitives[i].mat, lower[i], upper[i]);
    lower[i].array() -= EmbreeScene::kBoundsPadding;
    upper[i].array() += EmbreeScene::kBoundsPadding;
  }
};

namespace {

bool ToPrimitiveType(int mj_type, PrimitiveType& out) {
  switch (mj_type) {
    case mjGEOM_PLANE: out = PrimitiveType::kPlane; return true;
    case mjGEOM_SPHERE: out = PrimitiveType::kSphere; return true;
    case mjGEOM_CAPSULE: out = PrimitiveType::kCapsule; return true;
    case mjGEOM_ELLIPSOID: out = PrimitiveType::kEllipsoid; return true;
    case mjGEOM_CYLINDER: out = PrimitiveType::kCylinder; return true;
    case mjGEOM_BOX: out = PrimitiveType::kBox; return true;
    default: return false;
  }
}

// The box grown by p (m) on every side, as Embree's float bounds.
RTCBounds Padded(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double p) {
  RTCBounds b;
  b.lower_x = static_cast<float>(lo.x() - p);
  b.lower_y = static_cast<float>(lo.y() - p);
  b.lower_z = static_cast<float>(lo.z() - p);
  b.upper_x = static_cast<float>(hi.x() + p);
  b.upper_y = static_cast<float>(hi.y() + p);
  b.upper_z = static_cast<float>(hi.z() + p);
  b.align0 = b.align1 = 0.0f;
  return b;
}

void CopyPose(const mjData* d, int geom, Primitive& p) {
  for (int k = 0; k < 3; ++k) p.pos[k] = d->geom_xpos[3 * geom + k];
  for (int k = 0; k < 9; ++k) p.mat[k] = d->geom_xmat[9 * geom + k];
}

void ReadBodyPose(const mjData* d, int body, double pose[12]) {
  for (int k = 0; k < 3; ++k) pose[k] = d->xpos[3 * body + k];
  for (int k = 0; k < 9; ++k) pose[3 + k] = d->xmat[9 * body + k];
}

// Column-major 3x4 [R | t] of a pose (xpos, row-major xmat).
void ToEmbreeTransform(const double pose[12], float out[12]) {
  const double* R = pose + 3;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) out[3 * c + r] = static_cast<float>(R[3 * r + c]);
  }
  for (int r = 0; r < 3; ++r) out[9 + r] = static_cast<float>(pose[r]);
}

void BoundsCallback(const RTCBoundsFunctionArguments* args) {
  *args->bounds_o = static_cast<const EmbreeGeomSet*>(args->geometryUserPtr)->bounds[args->primID];
}

// Whether the ray enters the box [lo, hi] before `best` (slabs, with precomputed 1 / direction).
bool EntersBox(const Ray& r, const Eigen::Vector3d& inv, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
               double best) {
  const Eigen::Array3d t1 = (lo - r.origin).array() * inv.array(), t2 = (hi - r.origin).array() * inv.array();
  const double enter = t1.min(t2).maxCoeff(), leave = t1.max(t2).minCoeff();
  return leave >= enter && leave >= 0.0 && enter < best;
}

// Exact hit in double precision from the caller's ray; tfar is lowered (rounded up to float, so
// Embree never culls a hit that ties in double) so the traversal skips what lies beyond.
void IntersectCallback(const RTCIntersectFunctionNArguments* args) {
  const auto& set = *static_cast<const EmbreeGeomSet*>(args->geometryUserPtr);
  const Primitive& g = set.primitives[args->primID];
  const Eigen::Vector3d& lo = set.lower[args->primID];
  const Eigen::Vector3d& hi = set.upper[args->primID];
  const auto* ctx = reinterpret_cast<const CastContext*>(args->context);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  const bool upright = set.upright[args->primID] != 0;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned id = RTCRayN_id(rays, args->N, i);
    const Ray& r = ctx->rays[id];
    double t;
    if (upright) {
      t = IntersectUprightCylinder(g, r.origin.data(), r.direction.data());
    } else {
      if (!EntersBox(r, ctx->inverse_directions[id], lo, hi, ctx->best[id])) continue;
      t = IntersectPrimitive(g, r.origin.data(), r.direction.data());
    }
    if (t < 0.0 || !(t < ctx->best[id])) continue;
    ctx->best[id] = t;
    RTCRayN_tfar(rays, args->N, i) = RoundUpToFloat(t);
  }
}

void OnDeviceError(void* user, RTCError, const char* message) {
  *static_cast<std::string*>(user) = message ? message : "unknown Embree error";
}

}  // namespace

Result<std::unique_ptr<EmbreeScene>> EmbreeScene::Create(const mjModel* m, BodyPresence present) {
  std::unique_ptr<EmbreeScene> s(new EmbreeScene(m, std::move(present)));
  s->static_geoms_ = std::make_unique<EmbreeGeomSet>();
  std::map<int, std::size_t> body_index;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!SensorVisible(m, g)) continue;
    PrimitiveType type;
    if (!ToPrimitiveType(m->geom_type[g], type)) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, g);
      return MakeError(std::string("geom '") + (name ? name : std::to_string(g)) +
                       "' is seen by the sensors but is not a primitive (plane, sphere, capsule, ellipsoid, "
                       "cylinder, box): the embree ray backend cannot cast it; use sensors.ray_backend: mujoco");
    }
    Primitive p;
    p.type = type;
    for (int k = 0; k < 3; ++k) p.size[k] = m->geom_size[3 * g + k];
    const int body = m->geom_bodyid[g];
    EmbreeGeomSet* set = s->static_geoms_.get();
    const bool moving = m->body_weldid[body] != 0 || m->body_mocapid[body] >= 0;
    if (!moving && type == PrimitiveType::kPlane) {
      s->plane_geoms_.push_back(g);  // cast before the traversal, outside the BVH
      s->static_planes_.push_back(p);
      continue;
    }
    if (moving) {
      auto [it, fresh] = body_index.emplace(body, s->bodies_.size());
      if (fresh) {
        s->bodies_.emplace_back();
        s->bodies_.back().body = body;
        s->bodies_.back().geoms = std::make_unique<EmbreeGeomSet>();
      }
      set = s->bodies_[it->second].geoms.get();
    }
    set->geoms.push_back(g);
    set->primitives.push_back(p);
  }
  s->device_ = rtcNewDevice("threads=1");
  if (!s->device_) return MakeError("cannot create an Embree device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  rtcSetDeviceErrorFunction(s->device_, OnDeviceError, &s->error_);
  return s;
}

EmbreeScene::EmbreeScene(const mjModel* model, BodyPresence present) : model_(model), present_(std::move(present)) {}

EmbreeScene::~EmbreeScene() {
  for (MovingBody& b : bodies_) {
    if (b.scene) rtcReleaseScene(b.scene);
  }
  if (static_scene_) rtcReleaseScene(static_scene_);
  if (root_) rtcReleaseScene(root_);
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeScene::Check(const char* what) const {
  if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) throw std::runtime_error(std::string("Embree: ") + what + ": " + error_);
}

RTCScene EmbreeScene::MakeScene(EmbreeGeomSet& set) {
  RTCScene scene = rtcNewScene(device_);
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(set.primitives.size()));
  rtcSetGeometryUserData(geom, &set);
  rtcSetGeometryBoundsFunction(geom, BoundsCallback, nullptr);
  rtcSetGeometryIntersectFunction(geom, IntersectCallback);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  return scene;
}

RTCGeometry EmbreeScene::AddInstance(RTCScene child, const double pose[12]) {
  RTCGeometry inst = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(inst, child);
  float xfm[12];
  ToEmbreeTransform(pose, xfm);
  rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
  rtcCommitGeometry(inst);
  rtcAttachGeometry(root_, inst);
  rtcReleaseGeometry(inst);  // the root scene keeps it alive
  return inst;
}

void EmbreeScene::Build(const mjData* d) {
  const double unbounded = kPlaneExtent;
  root_ = rtcNewScene(device_);
  rtcSetSceneFlags(root_, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(root_, RTC_BUILD_QUALITY_LOW);
  for (std::size_t i = 0; i < plane_geoms_.size(); ++i) CopyPose(d, plane_geoms_[i], static_planes_[i]);
  // Static geoms: boxes in the world frame.
  EmbreeGeomSet& st = *static_geoms_;
  for (std::size_t i = 0; i < st.geoms.size(); ++i) {
    Primitive& p = st.primitives[i];
    CopyPose(d, st.geoms[i], p);
    st.half_extents.push_back(PrimitiveHalfExtents(p.type, p.size, unbounded));
    st.lower.emplace_back();
    st.upper.emplace_back();
    st.upright.push_back(0);
    st.PlaceInWorld(i);
    st.bounds.push_back(Padded(st.lower[i], st.upper[i], 0.0));
  }
  if (!st.geoms.empty()) {
    static_scene_ = MakeScene(st);
    const double identity[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    AddInstance(static_scene_, identity);
  }
  // Moving bodies: boxes in the body frame (geom_pos / geom_quat are relative to the body).
  for (MovingBody& b : bodies_) {
    EmbreeGeomSet& set = *b.geoms;
    for (std::size_t i = 0; i < set.geoms.size(); ++i) {
      const int g = set.geoms[i];
      Primitive& p = set.primitives[i];
      double local_mat[9];
      mju_quat2Mat(local_mat, model_->geom_quat + 4 * g);
      set.half_extents.push_back(PrimitiveHalfExtents(p.type, p.size, unbounded));
      Eigen::Vector3d lo, hi;
      PrimitiveWorldBox(set.half_extents[i], model_->geom_pos + 3 * g, local_mat, lo, hi);
      set.bounds.push_back(Padded(lo, hi, kBoundsPadding));
      CopyPose(d, g, p);
      set.lower.emplace_back();
      set.upper.emplace_back();
      set.upright.push_back(0);
      set.PlaceInWorld(i);
    }
    b.scene = MakeScene(set);
    ReadBodyPose(d, b.body, b.pose);
    b.instance = AddInstance(b.scene, b.pose);
    b.enabled = true;
  }
  built_ = true;
  Check("building the scene");
}

void EmbreeScene::Sync(const mjData* d) {
  bool changed = !built_;
  if (!built_) Build(d);
  for (MovingBody& b : bodies_) {
    const bool present = !present_ || present_(b.body);
    if (present != b.enabled) {
      if (present) {
        rtcEnableGeometry(b.instance);
      } else {
        rtcDisableGeometry(b.instance);
      }
      b.enabled = present;
      changed = true;
    }
    if (!present) continue;
    double pose[12];
    ReadBodyPose(d, b.body, pose);
    if (std::equal(pose, pose + 12, b.pose)) continue;
    std::copy(pose, pose + 12, b.pose);
    float xfm[12];
    ToEmbreeTransform(pose, xfm);
    rtcSetGeometryTransform(b.instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(b.instance);
    for (std::size_t i = 0; i < b.geoms->geoms.size(); ++i) {
      CopyPose(d, b.geoms->geoms[i], b.geoms->primitives[i]);
      b.geoms->PlaceInWorld(i);
    }
    changed = true;
  }
  if (changed) rtcCommitScene(root_);
  Check("updating the scene");
}

}  // namespace bipednav::sim
