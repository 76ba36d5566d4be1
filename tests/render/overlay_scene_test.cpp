// Overlay geometry without rendering: geoms land in a plain mjvScene array with the right
// type/position/size, cell runs cover exactly the input cells, and the geom cap holds.
#include "sim/render/overlay_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace bipednav::sim::render {
namespace {

struct SceneBuffer {
  explicit SceneBuffer(int maxgeom) : geoms(static_cast<std::size_t>(maxgeom)) {
    mjv_defaultScene(&scene);
    scene.geoms = geoms.data();
    scene.maxgeom = maxgeom;
    scene.ngeom = 0;
  }
  std::vector<mjvGeom> geoms;
  mjvScene scene;
};

TEST(RenderOverlaySceneTest, CellRunsCoverExactlyTheInputCells) {
  std::mt19937_64 rng(42);
  std::bernoulli_distribution occupied(0.4);
  CellLayer layer;
  layer.cell_size = 0.05;
  std::set<std::pair<int, int>> truth;
  const Eigen::Vector2d origin(1.025, -3.975);
  for (int j = 0; j < 30; ++j) {
    for (int i = 0; i < 40; ++i) {
      if (!occupied(rng)) continue;
      truth.emplace(i, j);
      layer.centers.push_back(origin + layer.cell_size * Eigen::Vector2d(i, j));
      if (i % 7 == 0) layer.centers.push_back(layer.centers.back());  // duplicates are merged
    }
  }
  std::shuffle(layer.centers.begin(), layer.centers.end(), rng);
  std::set<std::pair<int, int>> covered;
  int cells_in_runs = 0;
  for (const CellRun& run : MergeCellRuns(layer)) {
    for (int k = 0; k < run.length; ++k) {
      const Eigen::Vector2d c = run.first_center + Eigen::Vector2d(k * layer.cell_size, 0.0);
      const Eigen::Vector2d idx = (c - origin) / layer.cell_size;
      covered.emplace(static_cast<int>(std::lround(idx.x())),
                      static_cast<int>(std::lround(idx.y())));
      ++cells_in_runs;
    }
  }
  EXPECT_EQ(covered, truth);
  EXPECT_EQ(cells_in_runs, static_cast<int>(truth.size()));  // no overlap between runs
}

TEST(RenderOverlaySceneTest, GeomsHaveTheRequestedPlacement) {
  SceneBuffer buf(100);
  OverlayScene overlay;
  CellLayer cells;
  cells.cell_size = 0.1;
  cells.z = 0.02;
  cells.thickness = 0.01;
  cells.centers = {{1.05, 2.05}, {1.15, 2.05}, {1.25, 2.05}};  // one run of three
  overlay.cells.push_back(cells);
  Polyline line;
  line.points = {{0.0, 0.0}, {3.0, 4.0}};
  line.width = 0.1;
  line.z = 0.03;
  overlay.polylines.push_back(line);
  Circle disc;
  disc.filled = true;
  disc.center = {-1.0, 0.5};
  disc.radius = 0.3;
  overlay.circles.push_back(disc);
  Arrow arrow;
  arrow.origin = {2.0, 1.0};
  arrow.yaw = M_PI / 2;
  arrow.length = 0.5;
  overlay.arrows.push_back(arrow);

  const OverlayStats stats = AppendOverlay(overlay, OverlayStyle{}, &buf.scene);
  ASSERT_EQ(stats.geoms_added, 4);
  ASSERT_EQ(buf.scene.ngeom, 4);
  EXPECT_EQ(CountOverlayGeoms(overlay, OverlayStyle{}), 4);
  const mjvGeom& a = buf.geoms[0];  // arrows first
  EXPECT_EQ(a.type, mjGEOM_ARROW);
  EXPECT_NEAR(a.pos[0], 2.0, 1e-6);
  EXPECT_NEAR(a.pos[1], 1.0, 1e-6);
  EXPECT_NEAR(a.size[2], 0.5, 1e-6);
  EXPECT_NEAR(a.mat[5], 1.0, 1e-6);  // local z axis (third column) points along world +y
  const mjvGeom& d = buf.geoms[1];
  EXPECT_EQ(d.type, mjGEOM_CYLINDER);
  EXPECT_NEAR(d.size[0], 0.3, 1e-6);
  const mjvGeom& s = buf.geoms[2];
  EXPECT_EQ(s.type, mjGEOM_CAPSULE);
  EXPECT_NEAR(s.pos[0], 1.5, 1e-6);
  EXPECT_NEAR(s.pos[1], 2.0, 1e-6);
  EXPECT_NEAR(s.pos[2], 0.03, 1e-6);
  EXPECT_NEAR(s.size[0], 0.05, 1e-6);
  EXPECT_NEAR(s.size[2], 2.5, 1e-6);  // half of the 5 m segment
  const mjvGeom& b = buf.geoms[3];
  EXPECT_EQ(b.type, mjGEOM_BOX);
  EXPECT_NEAR(b.pos[0], 1.15, 1e-6);
  EXPECT_NEAR(b.pos[1], 2.05, 1e-6);
  EXPECT_NEAR(b.pos[2], 0.02, 1e-6);
  EXPECT_NEAR(b.size[0], 0.15, 1e-6);
  EXPECT_NEAR(b.size[1], 0.05, 1e-6);
  EXPECT_NEAR(b.size[2], 0.005, 1e-6);
  for (const mjvGeom* g : {&a, &d, &s, &b}) {
    EXPECT_EQ(g->category, mjCAT_DECOR);
    EXPECT_FLOAT_EQ(g->emission, OverlayStyle{}.emission);
  }
}

TEST(RenderOverlaySceneTest, RingUsesConfiguredSegmentsOnTheCircle) {
  SceneBuffer buf(100);
  OverlayScene overlay;
  Circle ring;
  ring.center = {1.0, -2.0};
  ring.radius = 0.5;
  overlay.circles.push_back(ring);
  OverlayStyle style;
  style.ring_segments = 12;
  EXPECT_EQ(AppendOverlay(overlay, style, &buf.scene).geoms_added, 12);
  for (int k = 0; k < 12; ++k) {
    const mjvGeom& g = buf.geoms[static_cast<std::size_t>(k)];
    const double r = std::hypot(g.pos[0] - 1.0, g.pos[1] + 2.0);
    EXPECT_NEAR(r, 0.5 * std::cos(M_PI / 12), 1e-5);  // chord midpoints
  }
}

TEST(RenderOverlaySceneTest, CapKeepsMarkersFirstAndNeverOverflows) {
  SceneBuffer buf(10);
  buf.scene.ngeom = 4;  // pretend the model used some geoms
  OverlayScene overlay;
  overlay.arrows.resize(2);
  Polyline p;
  for (int k = 0; k < 20; ++k) p.points.emplace_back(0.1 * k, 0.1 * (k % 2));  // zigzag
  overlay.polylines.push_back(p);
  OverlayStats stats = AppendOverlay(overlay, OverlayStyle{}, &buf.scene);
  EXPECT_EQ(buf.scene.ngeom, 10);
  EXPECT_EQ(stats.geoms_added, 6);
  EXPECT_EQ(stats.geoms_dropped, 2 + 19 - 6);
  EXPECT_EQ(buf.geoms[4].type, mjGEOM_ARROW);
  EXPECT_EQ(buf.geoms[5].type, mjGEOM_ARROW);

  SceneBuffer roomy(100);
  stats = AppendOverlay(overlay, OverlayStyle{}, &roomy.scene, 3);
  EXPECT_EQ(stats.geoms_added, 3);
  EXPECT_EQ(roomy.scene.ngeom, 3);
}

double DistanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& line) {
  double best = (p - line.front()).norm();
  for (std::size_t k = 1; k < line.size(); ++k) {
    // Brute force: sample the segment finely.
    for (int s = 0; s <= 1000; ++s) {
      const Eigen::Vector2d q = line[k - 1] + (s / 1000.0) * (line[k] - line[k - 1]);
      best = std::min(best, (p - q).norm());
    }
  }
  return best;
}

TEST(RenderOverlaySceneTest, SimplifiedPolylineStaysWithinTolerance) {
  // A grid path (D*-like): straight runs between corners collapse to the corners.
  std::vector<Eigen::Vector2d> grid;
  for (int k = 0; k <= 10; ++k) grid.emplace_back(0.1 * k, 0.0);
  for (int k = 1; k <= 10; ++k) grid.emplace_back(1.0, 0.1 * k);
  for (int k = 1; k <= 5; ++k) grid.emplace_back(1.0 + 0.1 * k, 1.0 + 0.1 * k);
  const auto corners = SimplifyPolyline(grid, 0.005);
  ASSERT_EQ(corners.size(), 4U);
  EXPECT_TRUE(corners[1].isApprox(Eigen::Vector2d(1.0, 0.0)));
  EXPECT_TRUE(corners[2].isApprox(Eigen::Vector2d(1.0, 1.0)));
  // A noisy random walk: every input point is within tolerance of the simplified line.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Eigen::Vector2d> walk;
  for (int k = 0; k < 200; ++k)
    walk.emplace_back(0.02 * k + noise(rng), 0.3 * std::sin(0.05 * k) + noise(rng));
  const double tol = 0.02;
  const auto simple = SimplifyPolyline(walk, tol);
  EXPECT_LT(simple.size(), walk.size());
  EXPECT_TRUE(simple.front().isApprox(walk.front()));
  EXPECT_TRUE(simple.back().isApprox(walk.back()));
  for (const auto& p : walk) EXPECT_LE(DistanceToPolyline(p, simple), tol + 1e-3);
  EXPECT_EQ(SimplifyPolyline(walk, 0.0).size(), walk.size());
}

TEST(RenderOverlaySceneTest, DegenerateInputsAddNothing) {
  SceneBuffer buf(10);
  OverlayScene overlay;
  Polyline p;
  p.points = {{1.0, 1.0}, {1.0, 1.0}};  // zero-length segment
  overlay.polylines.push_back(p);
  overlay.polylines.push_back(Polyline{});  // no points
  CellLayer empty;
  overlay.cells.push_back(empty);
  EXPECT_EQ(AppendOverlay(overlay, OverlayStyle{}, &buf.scene).geoms_added, 0);
}

}  // namespace
}  // namespace bipednav::sim::render
