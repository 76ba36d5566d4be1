// MovingObstacleTracker against analytic truth: clusters of hand-placed points (centroid,
// radius, 8-connectivity), a cylinder's visible arc fitted as its circle (a box corner's circle
// inside the box and covering it, a concave arc keeps its mean), a half-visible cylinder
// moving at a known velocity (the estimate converges to it, at the cylinder's centre), static
// and wall-like objects (never reported), two movers passing each other (no identity swap),
// coasting and track loss, and config validation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav/perception/moving_obstacle_tracker.hpp"

namespace bipednav::perception {
namespace {

MovingObstacleTracker Tracker(MovingObstacleTrackerConfig c = {}) { return MovingObstacleTracker::Create(c).value(); }

// The half of a vertical cylinder's surface that faces `viewer`, sampled every 3 cm of arc at
// heights 0.2 ... 1.4 m, with Gaussian range-like noise of `noise` metres.
void AddVisibleArc(PointList* out, const Eigen::Vector2d& centre, double radius, const Eigen::Vector2d& viewer,
                   double noise, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, noise);
  const Eigen::Vector2d to_viewer = (viewer - centre).normalized();
  const double facing = std::atan2(to_viewer.y(), to_viewer.x());
  const double step = 0.03 / radius;
  for (double a = facing - M_PI / 2; a <= facing + M_PI / 2; a += step) {
    for (double z = 0.2; z <= 1.4; z += 0.1) {
      const Eigen::Vector2d p = centre + (radius + n(rng)) * Eigen::Vector2d(std::cos(a), std::sin(a));
      out->emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(z));
    }
  }
}

TEST(MovingObstacleTracker, RejectsInvalidConfig) {
  auto bad = [](auto edit) {
    MovingObstacleTrackerConfig c;
    edit(c);
    return !MovingObstacleTracker::Create(c).ok();
  };
  EXPECT_TRUE(bad([](auto& c) { c.cell_size = 0.0; }));
  EXPECT_TRUE(bad([](auto& c) { c.gate = -1.0; }));
  EXPECT_TRUE(bad([](auto& c) { c.max_coast = std::nan(""); }));
  EXPECT_TRUE(bad([](auto& c) { c.min_history = 2.0; }));  // > history
  EXPECT_TRUE(bad([](auto& c) { c.min_hits = 1; }));
  EXPECT_TRUE(bad([](auto& c) { c.min_speed = -0.1; }));
  EXPECT_FALSE(bad([](auto&) {}));
}

TEST(MovingObstacleTracker, ClustersAreEightConnectedCellsWithCentroidAndCoveringRadius) {
  auto t = Tracker();
  // Cell size 0.1: points in cells (0,0), (1,1) (diagonal: same cluster) and (5,0) (apart).
  const PointList pts = {{0.05f, 0.05f, 0.5f}, {0.15f, 0.15f, 0.5f}, {0.55f, 0.05f, 0.5f}, {0.55f, 0.05f, 1.0f}};
  const auto clusters = t.ClusterPoints(pts);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].position.x(), 0.10, 1e-6);
  EXPECT_NEAR(clusters[0].position.y(), 0.10, 1e-6);
  EXPECT_EQ(clusters[0].points, 2);
  // Cell centres (0.05, 0.05) and (0.15, 0.15) are 0.0707 from the mean, plus half a cell.
  EXPECT_NEAR(clusters[0].radius, std::sqrt(0.005) + 0.05, 1e-6);
  EXPECT_NEAR(clusters[1].position.x(), 0.55, 1e-6);
  EXPECT_EQ(clusters[1].points, 2);
  EXPECT_NEAR(clusters[1].radius, 0.05, 1e-6);
  EXPECT_TRUE(t.ClusterPoints({}).empty());
}

TEST(MovingObstacleTracker, EstimatesTheVelocityOfAWalkingCylinder) {
  auto t = Tracker();
  std::mt19937 rng(3);
  const Eigen::Vector2d start(3.0, -1.0), velocity(0.3, 0.5), viewer(0.0, 0.0);
  for (int k = 0; k <= 20; ++k) {  // 2 s at 10 Hz
    const double stamp = 0.1 * k;
    PointList pts;
    AddVisibleArc(&pts, start + velocity * stamp, 0.25, viewer, 0.01, rng);
    t.Update(pts, stamp);
    if (k < 3) {
      EXPECT_TRUE(t.Moving().empty()) << "reported before min_hits / min_history at k=" << k;
    }
  }
  const auto moving = t.Moving();
  ASSERT_EQ(moving.size(), 1u);
  EXPECT_NEAR(moving[0].velocity.x(), velocity.x(), 0.05);
  EXPECT_NEAR(moving[0].velocity.y(), velocity.y(), 0.05);
  EXPECT_EQ(moving[0].hits, 21);
  EXPECT_DOUBLE_EQ(moving[0].stamp, 2.0);
  // The circle fitted to the visible arc is the cylinder (its centroid would lie 2r/π = 0.16 m
  // in front of the centre, towards the viewer); the radius covers the arc's cells about it.
  const Eigen::Vector2d centre = start + velocity * 2.0;
  EXPECT_NEAR((moving[0].position - centre).norm(), 0.0, 0.02);
  EXPECT_GE(moving[0].radius, 0.25 + 0.05 - 0.01);
  EXPECT_LE(moving[0].radius, 0.25 + 0.05 + 0.1);
  // Its body radius is the cylinder's own (the fit, without the covering of its cells).
  EXPECT_NEAR(moving[0].body_radius, 0.25, 0.02);
}

TEST(MovingObstacleTracker, ACylindersClusterIsItsCircleAndABoxCornersCircleCoversIt) {
  std::mt19937 rng(11);
  const Eigen::Vector2d centre(2.5, 1.5), viewer(0.0, 0.0);
  PointList arc;
  AddVisibleArc(&arc, centre, 0.25, viewer, 0.015, rng);
  const auto fitted = Tracker().ClusterPoints(arc);
  ASSERT_EQ(fitted.size(), 1u);
  EXPECT_TRUE(fitted[0].fitted);
  EXPECT_NEAR((fitted[0].position - centre).norm(), 0.0, 0.02);
  // At least the fitted radius plus half a cell, and covering every point (a point lies within
  // half a cell's diagonal of its cell's centre, the disc reaches half a cell beyond it).
  EXPECT_GE(fitted[0].radius, 0.25 + 0.05 - 0.01);
  EXPECT_LE(fitted[0].radius, 0.25 + 0.05 + 0.1);
  for (const Eigen::Vector3f& p : arc) {
    EXPECT_LE((Eigen::Vector2d(p.x(), p.y()) - fitted[0].position).norm(), fitted[0].radius + 0.021);
  }
  // The body radius is the cylinder's (0.25 m): the covering radius lies 0.05-0.15 m beyond it.
  EXPECT_NEAR(fitted[0].body_radius, 0.25, 0.02);
  EXPECT_GE(fitted[0].radius - fitted[0].body_radius, 0.05 - 1e-9);
  // The mean and the extent are what the cluster had without the fit: the mean 2r/π towards
  // the viewer, the extent beyond the radius.
  EXPECT_NEAR((fitted[0].mean - (centre + (viewer - centre).normalized() * (2.0 * 0.25 / M_PI))).norm(), 0.0, 0.02);
  EXPECT_GT(fitted[0].extent_radius, 0.3);
  MovingObstacleTrackerConfig no_fit;
  no_fit.fit_circles = false;
  const auto plain = Tracker(no_fit).ClusterPoints(arc);
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_FALSE(plain[0].fitted);
  EXPECT_NEAR((plain[0].position - fitted[0].mean).norm(), 0.0, 1e-9);
  EXPECT_NEAR(plain[0].radius, fitted[0].extent_radius, 1e-9);
  EXPECT_NEAR(plain[0].body_radius, plain[0].radius, 1e-12);  // unfitted: no better size than the extent

  // A box's corner seen from the viewer: two 0.4 m faces meeting at (3, 0) towards the viewer.
  // Its circle lies behind the corner, inside the box, and its disc covers the faces' points.
  PointList corner;
  for (double s = 0.0; s <= 0.4; s += 0.01) {
    for (double z = 0.2; z <= 1.4; z += 0.1) {
      corner.emplace_back(static_cast<float>(3.0 + s * M_SQRT1_2), static_cast<float>(s * M_SQRT1_2), static_cast<float>(z));
      corner.emplace_back(static_cast<float>(3.0 + s * M_SQRT1_2), static_cast<float>(-s * M_SQRT1_2), static_cast<float>(z));
    }
  }
  const auto box = Tracker().ClusterPoints(corner);
  ASSERT_EQ(box.size(), 1u);
  EXPECT_GT(box[0].position.x(), box[0].mean.x());
  EXPECT_LT(box[0].position.x(), 3.0 + 0.4 * M_SQRT2);
  for (const Eigen::Vector3f& p : corner) {
    EXPECT_LE((Eigen::Vector2d(p.x(), p.y()) - box[0].position).norm(), box[0].radius + 0.021);
  }
}

TEST(MovingObstacleTracker, ACircleNearerTheSensorThanTheMeanIsNotTaken) {
  // The inside of a ring seen from its centre (a concave arc): the fitted circle's centre is the
  // viewer, nearer to it than the points' mean, so the cluster keeps its mean.
  PointList concave;
  const Eigen::Vector2d viewer(0.0, 0.0);
  for (double a = -1.2; a <= 1.2; a += 0.01) {
    for (double z = 0.2; z <= 1.4; z += 0.1) {
      concave.emplace_back(static_cast<float>(0.3 * std::cos(a)), static_cast<float>(0.3 * std::sin(a)), static_cast<float>(z));
    }
  }
  auto t = Tracker();
  ASSERT_TRUE(t.ClusterPoints(concave)[0].fitted) << "without a sensor origin the fit is taken";
  EXPECT_FALSE(t.ClusterPoints(concave, &viewer)[0].fitted);
  t.Update(concave, 0.0, viewer);
  const auto tracks = t.Tracks();
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_NEAR(tracks[0].position.x(), 0.3 * std::sin(1.2) / 1.2, 0.01) << "the mean of the arc, not the ring's centre at the viewer";
}

TEST(MovingObstacleTracker, StaticObjectsAndWallsAreNeverReported) {
  auto t = Tracker();
  std::mt19937 rng(5);
  for (int k = 0; k <= 30; ++k) {
    PointList pts;
    // A static cylinder seen from a viewer walking past (its visible arc turns with the view).
    const Eigen::Vector2d viewer(0.5 * 0.1 * k, 0.0);
    AddVisibleArc(&pts, {1.5, 1.0}, 0.15, viewer, 0.01, rng);
    // A 3 m wall at x = 4.
    for (double y = -1.5; y <= 1.5; y += 0.03) pts.emplace_back(4.0f, static_cast<float>(y), 0.5f);
    t.Update(pts, 0.1 * k);
  }
  EXPECT_TRUE(t.Moving().empty());
  const auto tracks = t.Tracks();
  ASSERT_EQ(tracks.size(), 1u) << "the wall is wider than max_cluster_radius and never tracked";
  EXPECT_NEAR(tracks[0].velocity.norm(), 0.0, 0.1);
}

TEST(MovingObstacleTracker, TwoMoversPassingEachOtherKeepTheirIdentities) {
  auto t = Tracker();
  std::mt19937 rng(9);
  // Two pedestrians on parallel lanes 1.0 m apart walking in opposite directions.
  for (int k = 0; k <= 30; ++k) {
    const double s = 0.1 * k;
    PointList pts;
    AddVisibleArc(&pts, {2.0 + 0.5 * s, 0.5}, 0.2, {0.0, 0.0}, 0.01, rng);
    AddVisibleArc(&pts, {3.5 - 0.5 * s, -0.5}, 0.2, {0.0, 0.0}, 0.01, rng);
    t.Update(pts, s);
  }
  const auto moving = t.Moving();
  ASSERT_EQ(moving.size(), 2u);
  for (const TrackedObstacle& m : moving) {
    const double expect_vx = m.position.y() > 0.0 ? 0.5 : -0.5;
    EXPECT_NEAR(m.velocity.x(), expect_vx, 0.06) << "track " << m.id;
    EXPECT_NEAR(m.velocity.y(), 0.0, 0.06) << "track " << m.id;
    EXPECT_EQ(m.hits, 31) << "track " << m.id << " lost its object on the way";
  }
}

TEST(MovingObstacleTracker, TracksCoastThenDropAndStaleFramesAreIgnored) {
  MovingObstacleTrackerConfig c;
  c.max_coast = 0.5;
  c.min_cluster_points = 1;
  c.min_thickness = 0.0;
  auto t = Tracker(c);
  const PointList blob = {{1.0f, 1.0f, 0.5f}};
  t.Update(blob, 1.0);
  ASSERT_EQ(t.Tracks().size(), 1u);
  const int first_id = t.Tracks()[0].id;
  t.Update(blob, 0.5);  // older than the last frame: ignored
  EXPECT_EQ(t.Tracks()[0].hits, 1);
  t.Update({}, 1.4);    // unseen for 0.4 s: coasting
  EXPECT_EQ(t.Tracks().size(), 1u);
  t.Update({}, 1.6);    // 0.6 s: dropped
  EXPECT_TRUE(t.Tracks().empty());
  t.Update(blob, 1.7);  // seen again: a new track
  ASSERT_EQ(t.Tracks().size(), 1u);
  EXPECT_NE(t.Tracks()[0].id, first_id);
}

TEST(MovingObstacleTracker, FarSmallAndJitteringClustersAreNotReported) {
  std::mt19937 rng(13);
  // The walking cylinder of the velocity test, 7 m from the sensor: beyond max_range (6 m).
  auto far = Tracker();
  auto near = Tracker();
  // A curved cluster drifting at 0.5 m/s whose centroid jumps +-0.12 m across its path every
  // frame: not one rigid object.
  auto zigzag = Tracker();
  // A straight 0.3 m piece of wall sliding along itself at 0.5 m/s (seen between the shadows of
  // nearer objects): too thin to be tracked at all.
  auto wall_piece = Tracker();
  // Stray returns: 3 points moving at 0.5 m/s, under min_cluster_points.
  auto stray = Tracker();
  for (int k = 0; k <= 20; ++k) {
    const double s = 0.1 * k;
    PointList cyl;
    AddVisibleArc(&cyl, {7.0, 0.5 * s}, 0.25, {0.0, 0.0}, 0.01, rng);
    far.Update(cyl, s, Eigen::Vector2d(0.0, 0.0));
    near.Update(cyl, s);  // no origin: no range rule
    PointList frag;
    const double side = (k % 2) ? 0.12 : -0.12;
    AddVisibleArc(&frag, {2.0 + 0.5 * s, side}, 0.15, {2.0 + 0.5 * s, -3.0}, 0.005, rng);
    zigzag.Update(frag, s);
    PointList piece;
    for (double d = -0.15; d <= 0.15; d += 0.01) piece.emplace_back(static_cast<float>(3.0 + 0.5 * s + d), 2.0f, 0.5f);
    wall_piece.Update(piece, s);
    const PointList few(3, Eigen::Vector3f(static_cast<float>(1.0 + 0.5 * s), 0.0f, 0.5f));
    stray.Update(few, s);
  }
  EXPECT_TRUE(far.Tracks().empty());
  ASSERT_EQ(near.Moving().size(), 1u);
  EXPECT_NEAR(near.Moving()[0].velocity.y(), 0.5, 0.05);
  ASSERT_EQ(zigzag.Tracks().size(), 1u) << "the fragment is tracked as one object";
  EXPECT_TRUE(zigzag.Moving().empty()) << "but not reported: it does not move rigidly";
  EXPECT_TRUE(stray.Tracks().empty());
  EXPECT_TRUE(wall_piece.Tracks().empty());
  const auto clusters = wall_piece.ClusterPoints({{0.0f, 0.0f, 0.5f}, {0.05f, 0.0f, 0.5f}, {0.1f, 0.0f, 0.5f}});
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_NEAR(clusters[0].thickness, 0.0, 1e-6);
}

}  // namespace
}  // namespace bipednav::perception
