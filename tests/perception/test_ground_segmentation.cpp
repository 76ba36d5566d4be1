// RANSAC ground segmentation on synthetic clouds with known truth: floor with boxes, tilted
// floors, a wall only, empty and tiny clouds, and a rendered depth frame of a floor with cylinders.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav/perception/cloud_filter.hpp"
#include "nav/perception/ransac_ground_segmenter.hpp"
#include "tests/perception/synthetic_scene.hpp"

namespace bipednav::perception {
namespace {

struct LabelledCloud {
  PointList points;
  std::vector<std::uint8_t> truth_ground;
};

void Add(LabelledCloud* c, const Eigen::Vector3f& p, bool ground) {
  c->points.push_back(p);
  c->truth_ground.push_back(ground ? 1 : 0);
}

// Floor z = f(x, y) sampled every 5 cm on [0, 4] x [-2, 2] with σ = 5 mm noise, plus box
// surfaces (sides and top) sampled every 3 cm from z = 0.08 m (twice D_threshold: points closer
// to the floor than D_threshold are indistinguishable from it by definition) to the top.
LabelledCloud FloorWithBoxes(const Eigen::Vector3f& floor_normal, float floor_z, std::uint64_t seed) {
  LabelledCloud c;
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.005f);
  const Eigen::Vector3f n = floor_normal.normalized();
  struct B { float x0, y0, x1, y1, h; };
  const B boxes[] = {{1.0f, -0.5f, 1.4f, -0.1f, 0.5f}, {2.0f, 0.5f, 2.5f, 1.5f, 1.0f}, {3.0f, -1.5f, 3.3f, -1.2f, 0.3f}};
  auto inside = [&](float x, float y) {
    for (const B& b : boxes) {
      if (x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1) return true;
    }
    return false;
  };
  for (float x = 0.0f; x <= 4.0f; x += 0.05f) {
    for (float y = -2.0f; y <= 2.0f; y += 0.05f) {
      if (inside(x, y)) continue;
      const float z = floor_z - (n.x() * x + n.y() * y) / n.z();
      Add(&c, {x, y, z + noise(rng)}, true);
    }
  }
  for (const B& b : boxes) {
    for (float z = 0.08f; z <= b.h; z += 0.03f) {
      for (float x = b.x0; x <= b.x1; x += 0.03f) {
        Add(&c, {x, b.y0, z}, false);
        Add(&c, {x, b.y1, z}, false);
      }
      for (float y = b.y0; y <= b.y1; y += 0.03f) {
        Add(&c, {b.x0, y, z}, false);
        Add(&c, {b.x1, y, z}, false);
      }
    }
    for (float x = b.x0; x <= b.x1; x += 0.03f) {
      for (float y = b.y0; y <= b.y1; y += 0.03f) Add(&c, {x, y, b.h}, false);
    }
  }
  return c;
}

struct Rates {
  double ground_as_ground = 0.0;
  double obstacle_as_obstacle = 0.0;
};

Rates Score(const LabelledCloud& c, const GroundSegmentation& s) {
  std::size_t g = 0, gg = 0, o = 0, oo = 0;
  for (std::size_t k = 0; k < c.points.size(); ++k) {
    if (c.truth_ground[k]) {
      ++g;
      gg += s.labels[k] == kGround;
    } else {
      ++o;
      oo += s.labels[k] == kObstacle;
    }
  }
  return Rates{g ? double(gg) / double(g) : 1.0, o ? double(oo) / double(o) : 1.0};
}

// These cases are built around the paper's 4 cm inlier band (bipednav's default is 8 cm, for the
// simulated D430's noise).
GroundSegmenterConfig PaperConfig() {
  GroundSegmenterConfig c;
  c.distance_threshold = 0.04;
  return c;
}

RansacGroundSegmenter Segmenter(GroundSegmenterConfig c = PaperConfig()) { return RansacGroundSegmenter::Create(c).value(); }

TEST(GroundSegmentation, FloorWithBoxesMeetsTruth) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const LabelledCloud c = FloorWithBoxes(Eigen::Vector3f::UnitZ(), 0.0f, seed);
    GroundSegmenterConfig cfg = PaperConfig();
    cfg.seed = seed;
    auto seg = Segmenter(cfg);
    const GroundSegmentation s = seg.Segment(c.points);
    ASSERT_TRUE(s.plane_found);
    EXPECT_EQ(s.hypotheses, 34);
    const Rates r = Score(c, s);
    EXPECT_GE(r.ground_as_ground, 0.99) << "seed " << seed;
    EXPECT_GE(r.obstacle_as_obstacle, 0.99) << "seed " << seed;
    EXPECT_EQ(s.ground.size() + s.obstacles.size(), c.points.size());
    EXPECT_GT(s.plane.normal.z(), 0.99f);
  }
}

TEST(GroundSegmentation, TiltedFloorWithinLimitIsGround) {
  // 8° slope (a sloped floor, or camera sway mis-modelled in the pose): still ground.
  const float a = 8.0f * static_cast<float>(M_PI) / 180.0f;
  const LabelledCloud c = FloorWithBoxes({std::sin(a), 0.0f, std::cos(a)}, 0.0f, 3);
  auto seg = Segmenter();
  const GroundSegmentation s = seg.Segment(c.points);
  ASSERT_TRUE(s.plane_found);
  EXPECT_NEAR(std::acos(s.plane.normal.z()), a, 0.02);
  EXPECT_GE(Score(c, s).ground_as_ground, 0.99);
  // Box points here are at heights relative to z = 0, not to the slope: no rate claim for them.
}

TEST(GroundSegmentation, SteepPlaneIsRejected) {
  // A 30° ramp is steeper than max_ground_tilt (15°): no plane, the fallback labels by height.
  LabelledCloud c;
  const float t = std::tan(30.0f * static_cast<float>(M_PI) / 180.0f);
  for (float x = 0.0f; x <= 2.0f; x += 0.05f) {
    for (float y = -1.0f; y <= 1.0f; y += 0.05f) Add(&c, {x, y, t * x}, t * x < 0.04f);
  }
  auto seg = Segmenter();
  const GroundSegmentation s = seg.Segment(c.points);
  EXPECT_FALSE(s.plane_found);
  const Rates r = Score(c, s);
  EXPECT_EQ(r.ground_as_ground, 1.0);
  EXPECT_EQ(r.obstacle_as_obstacle, 1.0);
}

TEST(GroundSegmentation, WallOnlyGivesObstaclesByFallbackRule) {
  // Facing a wall up close: the points lie on x = 0.6 from z = 0 to 1.5 m. Rule: no ground plane,
  // points with |z - ground_z| < D_threshold are ground, all others obstacles.
  LabelledCloud c;
  for (float z = 0.0f; z <= 1.5f; z += 0.02f) {
    for (float y = -0.6f; y <= 0.6f; y += 0.02f) Add(&c, {0.6f, y, z}, z < 0.04f);
  }
  auto seg = Segmenter();
  const GroundSegmentation s = seg.Segment(c.points);
  EXPECT_FALSE(s.plane_found);
  const Rates r = Score(c, s);
  EXPECT_EQ(r.ground_as_ground, 1.0);
  EXPECT_EQ(r.obstacle_as_obstacle, 1.0);
}

TEST(GroundSegmentation, BoxTopIsNotTakenForGround) {
  // Only a large box top at 0.5 m is in view: horizontal, but far from the expected ground height.
  LabelledCloud c;
  for (float x = 0.5f; x <= 1.5f; x += 0.02f) {
    for (float y = -0.5f; y <= 0.5f; y += 0.02f) Add(&c, {x, y, 0.5f}, false);
  }
  auto seg = Segmenter();
  const GroundSegmentation s = seg.Segment(c.points);
  EXPECT_FALSE(s.plane_found);
  EXPECT_EQ(s.obstacles.size(), c.points.size());
}

TEST(GroundSegmentation, EmptyAndTinyClouds) {
  auto seg = Segmenter();
  const GroundSegmentation empty = seg.Segment({});
  EXPECT_FALSE(empty.plane_found);
  EXPECT_TRUE(empty.ground.empty() && empty.obstacles.empty() && empty.labels.empty());
  EXPECT_EQ(empty.hypotheses, 0);
  const GroundSegmentation one = seg.Segment({{1.0f, 0.0f, 0.01f}});
  EXPECT_EQ(one.ground.size(), 1u);
  const GroundSegmentation two = seg.Segment({{1.0f, 0.0f, 0.01f}, {1.0f, 0.5f, 0.8f}});
  EXPECT_EQ(two.ground.size(), 1u);
  EXPECT_EQ(two.obstacles.size(), 1u);
  // Three floor points: a valid plane but fewer than min_ground_inliers; fallback agrees.
  const GroundSegmentation three = seg.Segment({{1, 0, 0}, {1, 1, 0}, {2, 0, 0}});
  EXPECT_FALSE(three.plane_found);
  EXPECT_EQ(three.ground.size(), 3u);
  // Identical points: degenerate samples only.
  const GroundSegmentation same = seg.Segment(PointList(50, Eigen::Vector3f(1.0f, 1.0f, 0.3f)));
  EXPECT_FALSE(same.plane_found);
  EXPECT_EQ(same.obstacles.size(), 50u);
}

TEST(GroundSegmentation, BelowGroundPointsAreDroppedOrObstacles) {
  LabelledCloud c = FloorWithBoxes(Eigen::Vector3f::UnitZ(), 0.0f, 4);
  const std::size_t n = c.points.size();
  for (int k = 0; k < 20; ++k) Add(&c, {1.0f + 0.05f * k, 1.9f, -0.08f}, false);  // reflections
  auto seg = Segmenter();
  const GroundSegmentation s = seg.Segment(c.points);
  ASSERT_TRUE(s.plane_found);
  EXPECT_EQ(s.below_ground, 20u);
  for (std::size_t k = n; k < c.points.size(); ++k) EXPECT_EQ(s.labels[k], kBelowGround);
  EXPECT_EQ(s.ground.size() + s.obstacles.size() + s.below_ground, c.points.size());
  GroundSegmenterConfig literal;
  literal.below_ground_is_obstacle = true;  // the paper's literal rule: every outlier is an obstacle
  auto seg2 = Segmenter(literal);
  const GroundSegmentation s2 = seg2.Segment(c.points);
  EXPECT_EQ(s2.below_ground, 0u);
  for (std::size_t k = n; k < c.points.size(); ++k) EXPECT_EQ(s2.labels[k], kObstacle);
}

TEST(GroundSegmentation, SameSeedSameResult) {
  const LabelledCloud c = FloorWithBoxes(Eigen::Vector3f::UnitZ(), 0.0f, 9);
  auto a = Segmenter();
  auto b = Segmenter();
  const GroundSegmentation sa = a.Segment(c.points);
  const GroundSegmentation sb = b.Segment(c.points);
  EXPECT_EQ(sa.labels, sb.labels);
  EXPECT_EQ(sa.plane.d, sb.plane.d);
}

TEST(GroundSegmentation, RenderedDepthFrameOfFloorAndCylinders) {
  synthetic::Scene scene;
  scene.cylinders = {{1.5, 0.2, 0.15, 1.2}, {1.2, -0.6, 0.15, 1.2}, {2.2, 0.8, 0.25, 1.7}};
  synthetic::CameraModel cam;
  const Eigen::Isometry3d base = synthetic::BaseInOdom(0.0, 0.0, 0.0);
  const DepthCloud front = synthetic::RenderDepth(scene, cam, synthetic::FrontCameraToBase(), base);
  auto filter = CloudFilter::Create({}).value();
  const FilteredCloud f = filter.Filter({front}, base);
  ASSERT_GT(f.points.size(), 500u);
  auto seg = Segmenter();
  const GroundSegmentation s = seg.Segment(f.points);
  ASSERT_TRUE(s.plane_found);
  // Truth after the voxel grid: floor voxels have centroid z = 0 (noise-free floor); a point at
  // least 2 D_threshold high is on a cylinder. Voxels mixing both are left out.
  std::size_t g = 0, gg = 0, o = 0, oo = 0;
  for (std::size_t k = 0; k < f.points.size(); ++k) {
    const float z = f.points[k].z();
    if (std::fabs(z) < 1e-4f) {
      ++g;
      gg += s.labels[k] == kGround;
    } else if (z > 0.08f) {
      ++o;
      oo += s.labels[k] == kObstacle;
    }
  }
  ASSERT_GT(o, 50u);
  EXPECT_GE(double(gg) / double(g), 0.99);
  EXPECT_GE(double(oo) / double(o), 0.99);
}

// The failure the least-squares refit fixes (found in the simulator): a depth frame with the
// D430's range² noise, 8 cm band, two cameras' worth of far floor. A 3-point winner can be tilted
// by several degrees and offset by up to 10 cm, which labels the floor at 2.5-2.9 m obstacle
// and marks phantom cells in the map; the refit plane is the floor.
TEST(GroundSegmentation, RefitPlaneIsTheFloorUnderFarRangeStereoNoise) {
  synthetic::Scene scene;
  scene.cylinders = {{1.5, 0.2, 0.15, 1.2}, {2.2, 0.8, 0.25, 1.7}};
  synthetic::CameraModel cam;
  cam.width = 106;
  cam.height = 60;
  CloudFilterConfig fc;
  fc.median.window = 1;  // the raw noise: the segmenter alone must cope with it
  auto filter = CloudFilter::Create(fc).value();
  GroundSegmenterConfig gc;
  gc.distance_threshold = 0.08;
  std::mt19937 rng(11);
  int frames = 0;
  for (double yaw = 0.0; yaw < 2.0 * M_PI; yaw += 0.4, ++frames) {
    const Eigen::Isometry3d base = synthetic::BaseInOdom(0.0, 0.0, yaw);
    DepthCloud front = synthetic::RenderDepth(scene, cam, synthetic::FrontCameraToBase(), base);
    synthetic::AddStereoNoise(&front, 0.0036, rng);
    const FilteredCloud f = filter.Filter({front}, base);
    gc.seed = 100 + static_cast<std::uint64_t>(frames);
    auto seg = Segmenter(gc);
    const GroundSegmentation s = seg.Segment(f.points);
    ASSERT_TRUE(s.plane_found);
    EXPECT_GT(s.plane.normal.z(), std::cos(0.5 * M_PI / 180.0)) << "yaw " << yaw;  // within 0.5°
    EXPECT_NEAR(s.plane.d, 0.0f, 0.01f) << "yaw " << yaw;                         // within 1 cm
    // Far floor (no cylinder within 0.3 m): every point is ground.
    std::size_t far_floor = 0, far_floor_ground = 0;
    for (std::size_t k = 0; k < f.points.size(); ++k) {
      const Eigen::Vector3f& p = f.points[k];
      if (std::hypot(p.x(), p.y()) < 2.0f || std::fabs(p.z()) > 0.05f) continue;
      bool near_cylinder = false;
      for (const synthetic::Cylinder& c : scene.cylinders) {
        near_cylinder |= std::hypot(p.x() - c.x, p.y() - c.y) < c.radius + 0.3;
      }
      if (near_cylinder) continue;
      ++far_floor;
      far_floor_ground += s.labels[k] == kGround;
    }
    ASSERT_GT(far_floor, 50u);
    EXPECT_EQ(far_floor_ground, far_floor) << "yaw " << yaw;
  }
}

}  // namespace
}  // namespace bipednav::perception
