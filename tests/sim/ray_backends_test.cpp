// The ray backends beyond the scenario world: the analytic primitives against a brute-force
// marching reference (sign changes of each shape's implicit function, bisected), every primitive
// MuJoCo has (planes finite, tilted and of other groups, spheres, capsules, ellipsoids,
// cylinders, boxes, posed arbitrarily, on static and mocap bodies, invisible ones included) cast
// by embree and culled against mj_ray within 1e-9 m, before and after the mocap body moves;
// absent bodies disabled; thread count irrelevant bit for bit; non-primitive geoms refused.
#include <cmath>
#include <Eigen/Geometry>
#include <random>

#include "sim/sensors/culled_ray_caster.hpp"
#include "sim/sensors/embree_ray_caster.hpp"
#include "sim/sensors/mujoco_ray_caster.hpp"
#include "sim/sensors/ray_primitives.hpp"
#include "sim_test_util.hpp"

namespace bipednav::sim {
namespace {

// ---- primitives against a marching reference --------------------------------------------------

// Implicit function of the solid (negative inside, zero on the surface), in the geom frame.
double Implicit(const Primitive& g, const Eigen::Vector3d& p) {
  const double* s = g.size;
  switch (g.type) {
    case PrimitiveType::kPlane: return p.z();
    case PrimitiveType::kSphere: return p.norm() - s[0];
    case PrimitiveType::kCapsule: return Eigen::Vector3d(p.x(), p.y(), std::max(0.0, std::abs(p.z()) - s[1])).norm() - s[0];
    case PrimitiveType::kEllipsoid: return p.cwiseQuotient(Eigen::Vector3d(s[0], s[1], s[2])).squaredNorm() - 1.0;
    case PrimitiveType::kCylinder: return std::max(std::hypot(p.x(), p.y()) - s[0], std::abs(p.z()) - s[1]);
    case PrimitiveType::kBox: return (p.cwiseAbs() - Eigen::Vector3d(s[0], s[1], s[2])).maxCoeff();
  }
  return 1.0;
}

double ImplicitWorld(const Primitive& g, const Eigen::Vector3d& x) {
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(g.mat);
  return Implicit(g, R.transpose() * (x - Eigen::Map<const Eigen::Vector3d>(g.pos)));
}

// First sign change of the implicit function along the ray (step h), bisected; -1 if none.
double March(const Primitive& g, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double h) {
  double f0 = ImplicitWorld(g, o);
  for (double t = h; t <= t_max; t += h) {
    const double f1 = ImplicitWorld(g, o + t * d);
    if ((f0 > 0.0) != (f1 > 0.0)) {
      double lo = t - h, hi = t;
      for (int k = 0; k < 80; ++k) {
        const double mid = 0.5 * (lo + hi);
        ((ImplicitWorld(g, o + mid * d) > 0.0) == (f0 > 0.0) ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    f0 = f1;
  }
  return -1.0;
}

TEST(RayPrimitivesTest, FirstSurfaceCrossingMatchesMarchingReference) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.2, 1.0);
  const PrimitiveType types[] = {PrimitiveType::kSphere, PrimitiveType::kCapsule, PrimitiveType::kEllipsoid,
                                 PrimitiveType::kCylinder, PrimitiveType::kBox, PrimitiveType::kPlane};
  for (PrimitiveType type : types) {
    int compared = 0, hits = 0, inside = 0, thin_chords = 0;
    for (int shape = 0; shape < 20; ++shape) {
      Primitive g;
      g.type = type;
      for (double& s : g.size) s = pos(rng);
      if (type == PrimitiveType::kPlane) g.size[0] = g.size[1] = 0.0;  // unbounded
      const Eigen::Matrix3d R = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(g.mat) = R;
      for (double& c : g.pos) c = 0.5 * u(rng);
      for (int k = 0; k < 100; ++k) {
        const Eigen::Vector3d o = 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        // aim near the centre so that most rays hit
        const Eigen::Vector3d d = (Eigen::Map<const Eigen::Vector3d>(g.pos) + 0.6 * Eigen::Vector3d(u(rng), u(rng), u(rng)) - o).normalized();
        const double t = IntersectPrimitive(g, o.data(), d.data());
        double ref = March(g, o, d, 8.0, 2e-3);
        // The plane is one-sided: mj_ray sees it only from the front (+z of the geom frame).
        if (type == PrimitiveType::kPlane && ref >= 0.0 && (R.transpose() * d).z() >= 0.0) ref = -1.0;
        ++compared;
        inside += ImplicitWorld(g, o) < 0.0;
        if (ref < 0.0 && t >= 0.0) {
          // a chord shorter than the marching step: the analytic hit must lie on the surface
          ++thin_chords;
          EXPECT_NEAR(ImplicitWorld(g, o + t * d), 0.0, 1e-9);
          continue;
        }
        ASSERT_EQ(ref < 0.0, t < 0.0) << "type " << static_cast<int>(type) << " ray " << k << " t " << t << " ref " << ref;
        if (ref < 0.0) continue;
        ++hits;
        EXPECT_NEAR(t, ref, 1e-9) << "type " << static_cast<int>(type);
      }
    }
    EXPECT_GT(hits, compared / 3) << static_cast<int>(type);
    if (type != PrimitiveType::kPlane) {
      EXPECT_GT(inside, 0) << "no origin inside type " << static_cast<int>(type);
    }
    EXPECT_LT(thin_chords, compared / 100) << static_cast<int>(type);
  }
}

// The upright cylinder's early answers (a miss of the infinite tube, a side entry within the
// height) give exactly what the general intersection gives: rays from outside, from inside, from
// above and below, vertical, horizontal and grazing the rim.
TEST(RayPrimitivesTest, UprightCylinderEqualsTheGeneralIntersection) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.1, 1.0);
  int hits = 0, side_entries = 0, caps = 0, rays = 0;
  for (int shape = 0; shape < 40; ++shape) {
    Primitive g;
    g.type = PrimitiveType::kCylinder;
    g.size[0] = pos(rng);
    g.size[1] = pos(rng);
    for (double& c : g.pos) c = 3.0 * u(rng);
    ASSERT_TRUE(IsUprightCylinder(g));
    const Eigen::Map<const Eigen::Vector3d> c(g.pos);
    for (int k = 0; k < 2000; ++k, ++rays) {
      Eigen::Vector3d o = c + 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      Eigen::Vector3d d = (c + 1.2 * Eigen::Vector3d(g.size[0] * u(rng), g.size[0] * u(rng), g.size[1] * u(rng)) - o);
      switch (k % 5) {
        case 0: d.z() = 0.0; break;                      // horizontal
        case 1: d.x() = d.y() = 0.0; break;              // vertical
        case 2: o = c + 0.5 * Eigen::Vector3d(g.size[0] * u(rng), g.size[0] * u(rng), g.size[1] * u(rng)); break;  // inside
        default: break;
      }
      if (d.norm() < 1e-9) continue;
      d.normalize();
      const double general = IntersectPrimitive(g, o.data(), d.data());
      const double upright = IntersectUprightCylinder(g, o.data(), d.data());
      ASSERT_EQ(general, upright) << "shape " << shape << " ray " << k;
      if (general < 0.0) continue;
      ++hits;
      const double z = o.z() + general * d.z() - g.pos[2];
      (std::abs(std::abs(z) - g.size[1]) < 1e-12 ? caps : side_entries)++;
    }
  }
  EXPECT_GT(hits, rays / 3);
  EXPECT_GT(caps, rays / 50);
  EXPECT_GT(side_entries, rays / 5);
  // Rim-grazing rays: tangent to the side, and through the cap's edge.
  Primitive g;
  g.type = PrimitiveType::kCylinder;
  g.size[0] = 0.25;
  g.size[1] = 0.5;
  for (const double offset : {0.25, 0.25 - 1e-12, 0.25 + 1e-12}) {
    const double o[3] = {-2.0, offset, 0.1}, d[3] = {1.0, 0.0, 0.0};
    EXPECT_EQ(IntersectPrimitive(g, o, d), IntersectUprightCylinder(g, o, d)) << offset;
    const double o2[3] = {-2.0, 0.0, 0.5 + 0.5 * offset - 0.125}, d2[3] = {1.0, 0.0, -0.25};
    EXPECT_EQ(IntersectPrimitive(g, o2, d2), IntersectUprightCylinder(g, o2, d2)) << offset;
  }
  g.mat[1] = 1e-17;  // not exactly the identity: the general path
  EXPECT_FALSE(IsUprightCylinder(g));
}

// ---- every MuJoCo primitive, embree and culled against mj_ray -----------------------------------

constexpr const char* kPrimitiveWorld = R"(
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.1"/>
    <geom name="tilted_plane" type="plane" size="1.0 0.6 0.1" pos="2 -2 0.8" euler="0.4 -0.3 0.2" group="3"/>
    <geom name="sphere" type="sphere" size="0.4" pos="2 1 0.6"/>
    <geom name="capsule" type="capsule" size="0.2 0.5" pos="-1.5 1.5 0.7" euler="0.7 0.2 0"/>
    <geom name="ellipsoid" type="ellipsoid" size="0.5 0.3 0.2" pos="-2 -1 0.6" euler="0.1 0.5 1.0"/>
    <geom name="cylinder" type="cylinder" size="0.3 0.6" pos="0 2.5 0.8" euler="0.5 0 0.3"/>
    <geom name="upright_cylinder" type="cylinder" size="0.2 0.7" pos="-2.5 1.5 0.7"/>
    <geom name="box" type="box" size="0.4 0.2 0.5" pos="0 -2.5 0.5" euler="0.2 0.3 0.9"/>
    <geom name="robot_part" type="box" size="0.5 0.5 0.5" pos="3 3 0.5" group="1"/>
    <geom name="invisible" type="sphere" size="0.5" pos="-3 3 0.5" rgba="1 1 1 0"/>
    <body name="mover" mocap="true" pos="1 0 0.5" euler="0 0 0.4">
      <geom name="mover_box" type="box" size="0.2 0.3 0.4" pos="0.3 0 0"/>
      <geom name="mover_cyl" type="cylinder" size="0.15 0.3" pos="-0.3 0.1 0.2" euler="1.2 0 0"/>
    </body>
  </worldbody>
</mujoco>
)";

struct ModelAndData {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  ~ModelAndData() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

void Load(const char* xml, ModelAndData& out) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string text = xml;
  ASSERT_EQ(mj_makeEmptyFileVFS(&vfs, "w.xml", static_cast<int>(text.size())), 0);
  std::copy(text.begin(), text.end(), static_cast<char*>(vfs.filedata[vfs.nfile - 1]));
  char error[1000] = {0};
  out.m = mj_loadXML("w.xml", &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  ASSERT_TRUE(out.m) << error;
  out.d = mj_makeData(out.m);
  mj_kinematics(out.m, out.d);
}

std::vector<Ray> RandomRays(std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Ray> rays;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d o(2.5 * u(rng), 2.5 * u(rng), 0.8 + 0.7 * u(rng));  // some inside geoms
    rays.push_back(Ray{o, Eigen::Vector3d(u(rng), u(rng), 0.6 * u(rng)).normalized()});
  }
  return rays;
}

// Compares against mj_ray (group 0, as the backends); returns the number of rays that hit each geom.
std::vector<int> ExpectSameAsMjRay(RayCaster& caster, const mjModel* m, const mjData* d, const std::vector<Ray>& rays) {
  std::vector<double> b;
  caster.Cast(rays, 20.0, b);
  std::vector<int> hits(m->ngeom, 0);
  const mjtByte groups[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < rays.size(); ++i) {
    int geom = -1;
    double a = mj_ray(m, d, rays[i].origin.data(), rays[i].direction.data(), groups, 1, -1, &geom);
    if (geom < 0 || a > 20.0) a = kNoHit;
    EXPECT_EQ(a == kNoHit, b[i] == kNoHit) << "ray " << i << ": " << a << " vs " << b[i];
    if (a == kNoHit || b[i] == kNoHit) continue;
    EXPECT_NEAR(a, b[i], 1e-9) << "ray " << i;
    ++hits[geom];
  }
  return hits;
}

// Every visible geom was hit at least `n` times; the invisible ones never.
void ExpectCoverage(const mjModel* m, const std::vector<int>& hits, int n) {
  for (int g = 0; g < m->ngeom; ++g) {
    const std::string name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name == "robot_part" || name == "invisible") {
      EXPECT_EQ(hits[g], 0) << name;
    } else {
      EXPECT_GE(hits[g], n) << name;
    }
  }
}

class PrimitiveWorldTest : public testing::MujocoTest, public ::testing::WithParamInterface<bool> {
 protected:
  std::unique_ptr<RayCaster> Make(const mjModel* m, const mjData* d, BodyPresence present = {}) {
    if (!GetParam()) return std::make_unique<CulledRayCaster>(m, d, 2);
    auto c = EmbreeRayCaster::Create(m, d, std::move(present), 2);
    EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error());
    return c.ok() ? std::move(*c) : nullptr;
  }
};

TEST_P(PrimitiveWorldTest, EveryPrimitiveMatchesMjRayAndFollowsTheMocapBody) {
  ModelAndData w;
  ASSERT_NO_FATAL_FAILURE(Load(kPrimitiveWorld, w));
  auto caster = Make(w.m, w.d);
  ASSERT_TRUE(caster);
  const std::vector<Ray> rays = RandomRays(11, 30000);
  ExpectCoverage(w.m, ExpectSameAsMjRay(*caster, w.m, w.d, rays), 100);
  // Move and turn the mocap body: the same caster must see it at its new pose.
  const int mocap = w.m->body_mocapid[mj_name2id(w.m, mjOBJ_BODY, "mover")];
  for (int step = 1; step <= 3; ++step) {
    w.d->mocap_pos[3 * mocap + 0] = 1.0 - 0.8 * step;
    w.d->mocap_pos[3 * mocap + 1] = 0.3 * step;
    const double yaw = 0.4 + 0.9 * step;
    w.d->mocap_quat[4 * mocap + 0] = std::cos(0.5 * yaw);
    w.d->mocap_quat[4 * mocap + 3] = std::sin(0.5 * yaw);
    mj_kinematics(w.m, w.d);
    const std::vector<int> hits = ExpectSameAsMjRay(*caster, w.m, w.d, RandomRays(100 + step, 10000));
    for (const char* name : {"mover_box", "mover_cyl"}) EXPECT_GE(hits[mj_name2id(w.m, mjOBJ_GEOM, name)], 10) << name << " step " << step;
  }
}

std::string Name(const ::testing::TestParamInfo<bool>& p) { return p.param ? "embree" : "culled"; }
INSTANTIATE_TEST_SUITE_P(EmbreeAndCulled, PrimitiveWorldTest, ::testing::Values(true, false), Name);

class EmbreeCasterTest : public testing::MujocoTest {};

TEST_F(EmbreeCasterTest, AbsentBodiesAreDisabledAndComeBack) {
  ModelAndData w;
  ASSERT_NO_FATAL_FAILURE(Load(kPrimitiveWorld, w));
  const int mover = mj_name2id(w.m, mjOBJ_BODY, "mover");
  bool present = true;
  auto caster = EmbreeRayCaster::Create(w.m, w.d, [&](int body) { return body != mover || present; }, 1);
  ASSERT_TRUE(caster.ok()) << caster.error();
  // a ray straight at the mover's box (centre (1 + 0.3 cos 0.4, 0.3 sin 0.4, 0.5)) from above
  const Eigen::Vector3d box_centre(1.0 + 0.3 * std::cos(0.4), 0.3 * std::sin(0.4), 0.5);
  const std::vector<Ray> ray = {Ray{box_centre + Eigen::Vector3d(0, 0, 2.0), Eigen::Vector3d(0, 0, -1)}};
  std::vector<double> r;
  for (bool p : {true, false, true}) {
    present = p;
    (*caster)->Cast(ray, 20.0, r);
    EXPECT_NEAR(r[0], p ? 1.6 : 2.5, 1e-9) << "present " << p;  // box top at z 0.9, else the floor
  }
}

TEST_F(EmbreeCasterTest, ThreadCountDoesNotChangeAnyRange) {
  ModelAndData w;
  ASSERT_NO_FATAL_FAILURE(Load(kPrimitiveWorld, w));
  const std::vector<Ray> rays = RandomRays(5, 20001);  // not a multiple of the packet size
  std::vector<std::vector<double>> results;
  for (int threads : {1, 2, 3}) {
    auto c = EmbreeRayCaster::Create(w.m, w.d, {}, threads);
    ASSERT_TRUE(c.ok()) << c.error();
    results.emplace_back();
    (*c)->Cast(rays, 20.0, results.back());
  }
  EXPECT_EQ(results[0], results[1]);
  EXPECT_EQ(results[0], results[2]);
}

TEST_F(EmbreeCasterTest, RefusesNonPrimitiveGeomsNamingThem) {
  ModelAndData w;
  ASSERT_NO_FATAL_FAILURE(Load(R"(
<mujoco>
  <asset><mesh name="tetra" vertex="0 0 0  1 0 0  0 1 0  0 0 1"/></asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.1"/>
    <geom name="rock" type="mesh" mesh="tetra" pos="1 0 0"/>
  </worldbody>
</mujoco>
)", w));
  auto c = EmbreeRayCaster::Create(w.m, w.d, {}, 1);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().find("'rock'"), std::string::npos) << c.error();
  EXPECT_NE(c.error().find("ray_backend"), std::string::npos) << c.error();
}

}  // namespace
}  // namespace bipednav::sim
