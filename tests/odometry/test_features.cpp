// Feature extraction against the ray caster's ground truth (which surface each point hit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "nav/odometry/feature_extractor.hpp"
#include "tests/odometry/test_util.hpp"

namespace bipednav::odometry {
namespace {

using namespace testing;

struct Labelled {
  LidarSweep sweep;
  std::vector<Hit> hits;
  std::map<std::pair<int, float>, std::size_t> by_ring_time;  // -> point index
};

Labelled Cast(const Scene& scene, const Eigen::Isometry3d& pose) {
  Labelled l;
  l.sweep = CastSweep(scene, Static(pose), 0.0, SweepOptions{}, &l.hits);
  for (std::size_t i = 0; i < l.sweep.points.size(); ++i)
    l.by_ring_time[{l.sweep.points[i].ring, l.sweep.points[i].time_in_sweep}] = i;
  return l;
}

std::size_t IndexOf(const Labelled& l, const FeaturePoint& f) { return l.by_ring_time.at({f.ring, f.time_in_sweep}); }

TEST(Features, FlatPointsLieOnPlanarSurfacesAndRespectGuards) {
  const Labelled l = Cast(Scene::FurnishedRoom(), Pose(0.3, 0.2, 1.5, 0.3));
  auto fe = FeatureExtractor::Create({});
  ASSERT_TRUE(fe.ok());
  const FeatureSet fs = fe->Extract(l.sweep);
  ASSERT_GT(fs.flat.size(), 200u);
  ASSERT_GT(fs.sharp.size(), 20u);
  int planar = 0;
  for (const FeaturePoint& f : fs.flat) {
    const Hit& h = l.hits[IndexOf(l, f)];
    planar += h.kind == HitKind::kPlane || h.kind == HitKind::kBox;
    // Near-parallel guard: the beam meets the surface at less than ~85 degrees incidence.
    const double c = std::abs(h.normal.dot(f.position.cast<double>().normalized()));
    EXPECT_GT(c, std::cos(86.0 * M_PI / 180.0));
  }
  EXPECT_GT(planar, static_cast<int>(0.97 * fs.flat.size()));
  // Features are spread: at most max_* per sector and ring.
  const auto& c = fe->config();
  EXPECT_LE(fs.sharp.size(), static_cast<std::size_t>(16 * c.sectors_per_ring * c.max_sharp_per_sector));
  EXPECT_LE(fs.flat.size(), static_cast<std::size_t>(16 * c.sectors_per_ring * c.max_flat_per_sector));
  EXPECT_LE(fs.less_sharp.size(), static_cast<std::size_t>(16 * c.sectors_per_ring * c.max_less_sharp_per_sector));
  std::map<int, int> per_ring;
  for (const FeaturePoint& f : fs.flat) per_ring[f.ring]++;
  EXPECT_GE(per_ring.size(), 12u);  // every ring that sees surfaces contributes
}

TEST(Features, OccludedPointsAreRejected) {
  // A wall 4 m ahead with a cylinder 1.5 m in front of it: wall points next to the cylinder's
  // silhouette (the occluded side of the depth jump) must not become features.
  Scene scene;
  scene.boxes.push_back(SceneBox{{4.0, 0.0}, {0.1, 10.0}, 0.0, 0.0, 3.0, {0, 0}});
  scene.cylinders.push_back(SceneCylinder{{1.5, 0.0}, 0.3, 0.0, 3.0, {0, 0}});
  const Labelled l = Cast(scene, Pose(0, 0, 1.5, 0.0));
  auto fe = FeatureExtractor::Create({});
  const FeatureSet fs = fe->Extract(l.sweep);
  const int K = fe->config().half_window;
  int silhouette_edges = 0;
  for (const FeatureCloud* cloud : {&fs.less_sharp, &fs.flat, &fs.less_flat}) {
    for (const FeaturePoint& f : *cloud) {
      const std::size_t i = IndexOf(l, f);
      if (l.hits[i].kind != HitKind::kBox) {
        silhouette_edges += cloud == &fs.less_sharp;
        continue;
      }
      // Neighbours in the same ring are 16 points apart in the sweep (one per column).
      for (int k = -K; k <= K; ++k) {
        const long j = static_cast<long>(i) + 16L * k;
        if (j < 0 || j >= static_cast<long>(l.hits.size()) || l.sweep.points[j].ring != f.ring) continue;
        EXPECT_NE(l.hits[j].kind, HitKind::kCylinder) << "wall feature next to the occluding cylinder";
      }
    }
  }
  EXPECT_GT(silhouette_edges, 4);  // the foreground silhouette is kept as edges
}

TEST(Features, SharpPointsAreAtCornersOrSilhouettes) {
  const Scene scene = Scene::FurnishedRoom();
  const Labelled l = Cast(scene, Pose(0.3, 0.2, 1.5, 0.3));
  auto fe = FeatureExtractor::Create({});
  const FeatureSet fs = fe->Extract(l.sweep);
  int good = 0;
  for (const FeaturePoint& f : fs.sharp) {
    const Hit& h = l.hits[IndexOf(l, f)];
    if (h.kind == HitKind::kCylinder) {
      ++good;
      continue;
    }
    // Else within 0.1 m of a vertical box edge or the top rim of a box (in the world frame).
    const Eigen::Vector3d w = Pose(0.3, 0.2, 1.5, 0.3) * f.position.cast<double>();
    bool near = false;
    for (const SceneBox& b : scene.boxes) {
      const Eigen::Vector2d local = Eigen::Rotation2Dd(-b.yaw) * (w.head<2>() - b.centre);
      const Eigen::Vector2d excess = (local.cwiseAbs() - 0.5 * b.size).cwiseAbs();
      near = near || (excess.x() < 0.1 && excess.y() < 0.1) || std::abs(w.z() - b.z_max) < 0.1;
    }
    good += near;
  }
  EXPECT_GT(good, static_cast<int>(0.9 * fs.sharp.size())) << fs.sharp.size();
}

TEST(Features, GroundReturnsAreNeverEdges) {
  // With 1.5 cm range noise Eq. (1) passes many floor returns as "edges"; the ground label
  // (ground_label.hpp) keeps them planar. Truth: the ray caster's hit kind (the hall's ground is
  // its only plane; walls are boxes).
  const Eigen::Isometry3d pose = Pose(0.3, 0.2, 1.5, 0.3);
  SweepOptions o;
  o.range_noise_sigma = 0.015;
  o.seed = 5;
  std::vector<Hit> hits;
  const LidarSweep sweep = CastSweep(Scene::Hall(), Static(pose), 0.0, o, &hits);
  std::map<std::pair<int, float>, std::size_t> index;
  for (std::size_t i = 0; i < sweep.points.size(); ++i) index[{sweep.points[i].ring, sweep.points[i].time_in_sweep}] = i;
  const auto on_ground = [&](const FeatureCloud& c) {
    int n = 0;
    for (const FeaturePoint& f : c) n += hits[index.at({f.ring, f.time_in_sweep})].kind == HitKind::kPlane ? 1 : 0;
    return n;
  };
  FeatureExtractorConfig off;
  off.ground.enabled = false;
  const FeatureSet before = FeatureExtractor::Create(off)->Extract(sweep);
  FeatureExtractorConfig on;
  on.ground.enabled = true;
  const FeatureSet after = FeatureExtractor::Create(on)->Extract(sweep);
  std::printf("floor edges %d -> %d of %zu, floor flat %d -> %d\n", on_ground(before.less_sharp), on_ground(after.less_sharp), after.less_sharp.size(), on_ground(before.flat), on_ground(after.flat));
  EXPECT_GT(on_ground(before.less_sharp), 100) << "the noise no longer makes floor edges: test is moot";
  // (A few remain where the ring above meets an obstacle at the same azimuth: measured 193 -> 11.)
  EXPECT_LT(10 * on_ground(after.less_sharp), on_ground(before.less_sharp));
  EXPECT_GT(10 * on_ground(after.flat), 9 * on_ground(before.flat));  // the planar constraint stays
  EXPECT_GT(after.sharp.size(), 50u);    // corners and silhouettes stay
}

TEST(Features, CreateRejectsBadConfig) {
  FeatureExtractorConfig c;
  c.flat_threshold = 2.0 * c.edge_threshold;
  EXPECT_FALSE(FeatureExtractor::Create(c).ok());
  c = {};
  c.half_window = 0;
  EXPECT_FALSE(FeatureExtractor::Create(c).ok());
  c = {};
  c.ground.azimuth_bin = 0.0;
  EXPECT_FALSE(FeatureExtractor::Create(c).ok());
  EXPECT_TRUE(FeatureExtractor::Create({}).ok());
}

}  // namespace
}  // namespace bipednav::odometry
