// The neighbour grid against brute force (every point's squared distance, sorted), for clouds of
// scattered points, points on planes and exact duplicates, queries inside and outside the cloud,
// and cell sizes from far below to far above the radius; and LOAM with 1 and 2 threads: the
// same features, correspondences and poses to the last bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "nav/odometry/neighbour_grid.hpp"
#include "tests/odometry/test_util.hpp"

namespace bipednav::odometry {
namespace {

using namespace testing;

FeatureCloud MixedCloud(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-4.0f, 4.0f);
  FeatureCloud c;
  for (int i = 0; i < 600; ++i) c.push_back(FeaturePoint{Eigen::Vector3f(u(rng), u(rng), 0.5f * u(rng))});
  for (int i = 0; i < 600; ++i) c.push_back(FeaturePoint{Eigen::Vector3f(u(rng), 2.0f, 0.3f * u(rng))});  // a wall
  for (int i = 0; i < 600; ++i) c.push_back(FeaturePoint{Eigen::Vector3f(u(rng), u(rng), -1.0f)});       // a floor
  for (int i = 0; i < 50; ++i) c.push_back(c[static_cast<std::size_t>(7 * i)]);                           // duplicates
  return c;
}

void BruteForce(const FeatureCloud& c, const Eigen::Vector3f& q, int k, double radius, std::vector<int>* idx,
                std::vector<float>* d2) {
  std::vector<std::pair<float, int>> all;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const float dx = c[i].position.x() - q.x(), dy = c[i].position.y() - q.y(), dz = c[i].position.z() - q.z();
    float d = 0.0f;
    d += dx * dx;
    d += dy * dy;
    d += dz * dz;
    if (static_cast<double>(d) <= radius * radius) all.emplace_back(d, static_cast<int>(i));
  }
  std::sort(all.begin(), all.end());
  idx->clear();
  d2->clear();
  for (std::size_t i = 0; i < all.size() && static_cast<int>(i) < k; ++i) {
    d2->push_back(all[i].first);
    idx->push_back(all[i].second);
  }
}

TEST(NeighbourGrid, MatchesBruteForceForAnyCellSize) {
  std::mt19937 rng(3);
  const FeatureCloud cloud = MixedCloud(rng);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f);
  std::vector<Eigen::Vector3f> queries;
  for (int i = 0; i < 300; ++i) queries.emplace_back(u(rng), u(rng), 0.5f * u(rng));
  for (int i = 0; i < 100; ++i) queries.push_back(cloud[static_cast<std::size_t>(13 * i)].position);  // on points
  std::vector<int> gi, bi;
  std::vector<float> gd, bd;
  for (double cell : {0.07, 0.5, 1.0, 3.0, 50.0}) {
    NeighbourGrid grid;
    grid.Build(cloud, cell);
    ASSERT_EQ(grid.size(), cloud.size());
    for (int k : {1, 5, 8}) {
      for (double radius : {0.2, 1.0, 2.5}) {
        for (const Eigen::Vector3f& q : queries) {
          const int n = grid.KnnWithin(q, k, radius, &gi, &gd);
          BruteForce(cloud, q, k, radius, &bi, &bd);
          ASSERT_EQ(n, static_cast<int>(bi.size())) << "cell " << cell << " k " << k << " r " << radius;
          ASSERT_EQ(gi, bi) << "cell " << cell << " k " << k << " r " << radius;
          ASSERT_EQ(gd, bd);
        }
      }
    }
  }
}

TEST(NeighbourGrid, EmptyAndSinglePointClouds) {
  NeighbourGrid grid;
  std::vector<int> idx;
  std::vector<float> d2;
  grid.Build({}, 0.5);
  EXPECT_EQ(grid.KnnWithin(Eigen::Vector3f::Zero(), 8, 1.0, &idx, &d2), 0);
  grid.Build({FeaturePoint{Eigen::Vector3f(1.0f, 2.0f, 3.0f)}}, 0.5);
  EXPECT_EQ(grid.KnnWithin(Eigen::Vector3f(1.0f, 2.0f, 3.5f), 8, 1.0, &idx, &d2), 1);
  EXPECT_FLOAT_EQ(d2[0], 0.25f);
  EXPECT_EQ(grid.KnnWithin(Eigen::Vector3f(1.0f, 2.0f, 4.5f), 8, 1.0, &idx, &d2), 0);
}

bool SamePoints(const FeatureCloud& a, const FeatureCloud& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].position != b[i].position || a[i].ring != b[i].ring || a[i].time_in_sweep != b[i].time_in_sweep) return false;
  return true;
}

TEST(ParallelLoam, OneAndTwoThreadsGiveIdenticalFeaturesAndPoses) {
  WalkOptions w;
  w.start = Eigen::Vector3d(-1.0, -0.5, 0.0);
  w.yaw_rate = {{1.0, 0.0}, {2.0, 0.4}};
  const Trajectory base = WalkingBaseTrajectory(w);
  const Eigen::Isometry3d s2b = DigitSensorToBase();
  const Trajectory sensor = SensorTrajectory(base, s2b);
  SweepOptions o;
  o.range_noise_sigma = 0.01;
  LidarOdometryConfig one, two;
  one.threads = 1;
  two.threads = 2;
  one.map.min_age = two.map.min_age = 0.0;
  auto a = LidarOdometry::Create(one), b = LidarOdometry::Create(two);
  ASSERT_TRUE(a.ok() && b.ok());
  const auto fe = FeatureExtractor::Create({});
  ParallelFor pool(2);
  int registered = 0;
  for (int k = 0; k < 25; ++k) {
    o.seed = 40 + static_cast<std::uint64_t>(k);
    LidarSweep sweep = CastSweep(Scene::FurnishedRoom(), sensor, k * o.period, o);
    sweep.sensor_to_base = s2b;
    const FeatureSet f1 = fe->Extract(sweep), f2 = fe->Extract(sweep, &pool);
    ASSERT_TRUE(SamePoints(f1.sharp, f2.sharp) && SamePoints(f1.less_sharp, f2.less_sharp) &&
                SamePoints(f1.flat, f2.flat) && SamePoints(f1.less_flat, f2.less_flat));
    MotionPrior prior;
    prior.base_in_odom = base(k * o.period + o.period) * Pose(0.02, -0.01, 0.0, 0.005);
    prior.base_motion = base(k * o.period).inverse() * base(k * o.period + o.period);
    prior.ground_z = 0.0;
    const ScanMatch ma = a->Match(sweep, prior), mb = b->Match(sweep, prior);
    ASSERT_EQ(ma.registered, mb.registered);
    ASSERT_EQ(ma.lines, mb.lines);
    ASSERT_EQ(ma.planes, mb.planes);
    ASSERT_TRUE(ma.base_in_odom.matrix() == mb.base_in_odom.matrix()) << "sweep " << k;
    ASSERT_TRUE(ma.planar_information == mb.planar_information);
    ASSERT_EQ(a->Insert(ma.base_in_odom), b->Insert(mb.base_in_odom));
    registered += ma.registered ? 1 : 0;
  }
  EXPECT_GT(registered, 20);
}

}  // namespace
}  // namespace bipednav::odometry
