// Perception + mapping timings on synthetic depth frames: a floor with the paper's nine
// cylinders (r = 0.15 m, sim 1) seen by the pelvis D430s (0.95 m high, pitched 45° down),
// rendered by analytic ray casting. Resolutions: 212 x 120 (proposed default) and 848 x 480
// (native). Baseline in the same run: PCL's RandomSampleConsensus plane fit with the same
// iteration count and threshold, against our RANSAC (the paper's rules).
#include <benchmark/benchmark.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <vector>

#include "nav/mapping/map_builder.hpp"
#include "tests/perception/synthetic_scene.hpp"

namespace bipednav {
namespace {

synthetic::Scene PaperScene() {
  synthetic::Scene s;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) s.cylinders.push_back({1.5 + 1.5 * i, 1.5 + 1.5 * j, 0.15, 1.2});
  }
  return s;
}

struct Frame {
  Eigen::Isometry3d base;
  Pose2D pose;
  std::vector<DepthCloud> clouds;  // front, rear
};

// Frames along a diagonal walk through the cylinder field.
std::vector<Frame> Frames(int width, int height, int count) {
  synthetic::CameraModel cam;
  cam.width = width;
  cam.height = height;
  const synthetic::Scene scene = PaperScene();
  std::vector<Frame> out;
  for (int k = 0; k < count; ++k) {
    Frame f;
    f.pose = Pose2D{0.5 + 0.05 * k, 0.5 + 0.04 * k, 0.7 + 0.01 * k};
    f.base = synthetic::BaseInOdom(f.pose.x, f.pose.y, f.pose.yaw);
    f.clouds.push_back(synthetic::RenderDepth(scene, cam, synthetic::FrontCameraToBase(), f.base));
    f.clouds.push_back(synthetic::RenderDepth(scene, cam, synthetic::RearCameraToBase(), f.base));
    out.push_back(std::move(f));
  }
  return out;
}

const std::vector<Frame>& CachedFrames(int width) {
  static const std::vector<Frame> low = Frames(212, 120, 20);
  static const std::vector<Frame> native = Frames(848, 480, 20);
  return width == 212 ? low : native;
}

// One camera frame: filter (crop, transform, pass-through, voxel) + RANSAC segmentation.
void BM_DepthFrame(benchmark::State& state) {
  const auto& frames = CachedFrames(static_cast<int>(state.range(0)));
  const bool both = state.range(1) == 2;
  auto filter = perception::CloudFilter::Create({}).value();
  auto seg = perception::RansacGroundSegmenter::Create({}).value();
  std::size_t k = 0, in = 0, out = 0, n = 0;
  for (auto _ : state) {
    const Frame& f = frames[k++ % frames.size()];
    std::vector<const DepthCloud*> clouds = {&f.clouds[0]};
    if (both) clouds.push_back(&f.clouds[1]);
    const perception::FilteredCloud fc = filter.Filter(clouds, f.base);
    const perception::GroundSegmentation s = seg.Segment(fc.points);
    benchmark::DoNotOptimize(s.obstacles.data());
    in += fc.stats.points_in;
    out += fc.stats.points_out;
    ++n;
  }
  state.counters["points_in"] = static_cast<double>(in) / static_cast<double>(n);
  state.counters["points_out"] = static_cast<double>(out) / static_cast<double>(n);
  state.counters["reduction_pct"] = 100.0 * (1.0 - static_cast<double>(out) / static_cast<double>(in));
}
BENCHMARK(BM_DepthFrame)->Args({212, 1})->Args({212, 2})->Args({848, 1})->Args({848, 2})->Unit(benchmark::kMillisecond);

void BM_FilterOnly(benchmark::State& state) {
  const auto& frames = CachedFrames(static_cast<int>(state.range(0)));
  auto filter = perception::CloudFilter::Create({}).value();
  std::size_t k = 0;
  for (auto _ : state) {
    const Frame& f = frames[k++ % frames.size()];
    benchmark::DoNotOptimize(filter.Filter({&f.clouds[0]}, f.base).points.data());
  }
}
BENCHMARK(BM_FilterOnly)->Arg(212)->Arg(848)->Unit(benchmark::kMillisecond);

// Baseline for the median step's cost: the same filter without it (the paper's pipeline).
void BM_FilterOnlyNoMedian(benchmark::State& state) {
  const auto& frames = CachedFrames(static_cast<int>(state.range(0)));
  perception::CloudFilterConfig config;
  config.median.window = 1;
  auto filter = perception::CloudFilter::Create(config).value();
  std::size_t k = 0;
  for (auto _ : state) {
    const Frame& f = frames[k++ % frames.size()];
    benchmark::DoNotOptimize(filter.Filter({&f.clouds[0]}, f.base).points.data());
  }
}
BENCHMARK(BM_FilterOnlyNoMedian)->Arg(212)->Arg(848)->Unit(benchmark::kMillisecond);

std::vector<perception::PointList> FilteredFrames(int width) {
  auto filter = perception::CloudFilter::Create({}).value();
  std::vector<perception::PointList> out;
  for (const Frame& f : CachedFrames(width)) out.push_back(filter.Filter({&f.clouds[0]}, f.base).points);
  return out;
}

void BM_SegmentOnly(benchmark::State& state) {
  const auto clouds = FilteredFrames(static_cast<int>(state.range(0)));
  auto seg = perception::RansacGroundSegmenter::Create({}).value();
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(seg.Segment(clouds[k++ % clouds.size()]).ground.data());
}
BENCHMARK(BM_SegmentOnly)->Arg(212)->Arg(848)->Unit(benchmark::kMicrosecond);

// Baseline: PCL's RANSAC plane model, same N (34) and threshold (0.04 m), plus labelling.
void BM_SegmentBaselinePcl(benchmark::State& state) {
  const auto clouds = FilteredFrames(static_cast<int>(state.range(0)));
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> pcl_clouds;
  for (const auto& c : clouds) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr p(new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& q : c) p->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
    pcl_clouds.push_back(p);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    auto cloud = pcl_clouds[k++ % pcl_clouds.size()];
    pcl::SampleConsensusModelPlane<pcl::PointXYZ>::Ptr model(new pcl::SampleConsensusModelPlane<pcl::PointXYZ>(cloud));
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, 0.04);
    ransac.setMaxIterations(34);
    ransac.setProbability(0.99);
    ransac.computeModel();
    std::vector<int> inliers;
    ransac.getInliers(inliers);
    benchmark::DoNotOptimize(inliers.data());
  }
}
BENCHMARK(BM_SegmentBaselinePcl)->Arg(212)->Arg(848)->Unit(benchmark::kMicrosecond);

std::vector<mapping::Observation> Observations(int width) {
  auto filter = perception::CloudFilter::Create({}).value();
  auto seg = perception::RansacGroundSegmenter::Create({}).value();
  std::vector<mapping::Observation> out;
  for (const Frame& f : CachedFrames(width)) {
    const auto fc = filter.Filter(f.clouds, f.base);
    auto s = seg.Segment(fc.points);
    mapping::Observation o;
    o.origin = fc.origin;
    o.obstacles = std::move(s.obstacles);
    o.free_points = std::move(s.ground);
    out.push_back(std::move(o));
  }
  return out;
}

// Local map (0.05 m, 6 m x 6 m, inflation): one fused frame pair + one update, robot moving (the
// window rolls nearly every update, so every update is a full-window update).
void BM_LocalMapUpdate(benchmark::State& state) {
  const auto obs = Observations(static_cast<int>(state.range(0)));
  const auto& frames = CachedFrames(static_cast<int>(state.range(0)));
  auto map = mapping::LocalMap::Create({}).value();
  std::size_t k = 0, changed = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % obs.size();
    map.AddObservation(obs[i]);
    changed += map.Update(frames[i].pose).changed_cells.size();
  }
  state.counters["changed_cells"] = static_cast<double>(changed) / static_cast<double>(k);
}
BENCHMARK(BM_LocalMapUpdate)->Arg(212)->Arg(848)->Unit(benchmark::kMicrosecond);

// Global map (0.1 m, 2 Hz): five buffered frame pairs (10 Hz cameras) per update.
void BM_GlobalMapUpdate(benchmark::State& state) {
  const auto obs = Observations(static_cast<int>(state.range(0)));
  const auto& frames = CachedFrames(static_cast<int>(state.range(0)));
  auto map = mapping::GlobalMap::Create({}).value();
  std::size_t k = 0;
  for (auto _ : state) {
    for (int f = 0; f < 5; ++f) map.AddObservation(obs[(k + static_cast<std::size_t>(f)) % obs.size()]);
    benchmark::DoNotOptimize(map.Update(frames[k % obs.size()].pose).changed_cells.data());
    k += 5;
  }
}
BENCHMARK(BM_GlobalMapUpdate)->Arg(212)->Arg(848)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace bipednav

BENCHMARK_MAIN();
