// Frames per second of headless render + encode (issue #8) on a moderate scene: a 12 m × 10 m
// floor, four walls, 20 primitives and the Digit model (models/digit.xml, 30 primitive geoms; a
// capsule stand-in if it is missing), with a typical navigation overlay.
//
// Cases (fps counter = frames per wall-clock second):
//   BM_Render/W/H             render + read-back only (fast settings: no shadows/MSAA/reflections)
//   BM_Encode/W/H             libx264 encode only (pre-rendered frame)
//   BM_RenderOverlay/W/H/t    render with the typical overlay, t=1 also with the text box
//   BM_RenderEncode/W/H       the --video pipeline: render with overlay + text, then encode
//   BM_RenderQuality/W/H/q    render with q=0: defaults (baseline), 1: 4× MSAA, 2: shadows,
//                             3: reflections (off by default), 4: coarse tessellation (12 slices,
//                             6 stacks instead of the model's 28/16)
// Counters: fps (wall clock) and cpu_ms_per_frame (process CPU time of all threads per frame; the
// better number on a loaded machine).
// Set BIPEDNAV_RENDER_BENCH_PNG=/path/frame.png to also write one rendered frame for inspection.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "sim/render/offscreen_renderer.hpp"
#include "sim/render/png_io.hpp"
#include "sim/render/video_encoder.hpp"

namespace bipednav::sim::render {
namespace {

// With `include_digit`, the project's Digit model (models/digit.xml, copied next to the scene
// file) stands in the middle; otherwise a capsule stand-in.
std::string SceneXml(bool include_digit) {
  std::ostringstream x;
  x << "<mujoco model='bench'>" << (include_digit ? "<include file='digit.xml'/>" : "")
    << "<visual><headlight ambient='0.3 0.3 0.3'/></visual>\n"
    << "<asset><texture name='grid' type='2d' builtin='checker' width='256' height='256' "
       "rgb1='0.8 0.8 0.8' rgb2='0.6 0.6 0.6'/><material name='floor' texture='grid' "
       "texrepeat='12 10'/></asset>\n<worldbody>\n"
    << "<light pos='0 0 8' dir='0 0 -1' directional='true' castshadow='true'/>\n"
    << "<geom type='plane' size='6 5 0.1' material='floor'/>\n"
    << "<geom type='box' pos='0 5 0.5' size='6 0.05 0.5' rgba='0.7 0.7 0.6 1'/>\n"
    << "<geom type='box' pos='0 -5 0.5' size='6 0.05 0.5' rgba='0.7 0.7 0.6 1'/>\n"
    << "<geom type='box' pos='6 0 0.5' size='0.05 5 0.5' rgba='0.7 0.7 0.6 1'/>\n"
    << "<geom type='box' pos='-6 0 0.5' size='0.05 5 0.5' rgba='0.7 0.7 0.6 1'/>\n";
  for (int k = 0; k < 20; ++k) {
    const double px = -4.5 + 1.5 * (k % 7);
    const double py = -3.5 + 2.3 * (k / 7);
    if (k % 3 == 0) {
      x << "<geom type='cylinder' pos='" << px << " " << py << " 0.6' size='0.15 0.6' "
        << "rgba='0.2 0.5 0.8 1'/>\n";
    } else if (k % 3 == 1) {
      x << "<geom type='box' pos='" << px << " " << py << " 0.5' size='0.25 0.5 0.5' "
        << "rgba='0.8 0.5 0.2 1'/>\n";
    } else {
      x << "<geom type='sphere' pos='" << px << " " << py << " 0.3' size='0.3' "
        << "rgba='0.3 0.7 0.3 1'/>\n";
    }
  }
  if (!include_digit) {
    x << "<body name='robot' pos='0 0 1.0'><freejoint/>"
      << "<geom type='box' size='0.15 0.2 0.25' rgba='0.3 0.3 0.3 1'/>"
      << "<geom type='capsule' fromto='0 0.09 -0.2 0 0.09 -0.95' size='0.05'/>"
      << "<geom type='capsule' fromto='0 -0.09 -0.2 0 -0.09 -0.95' size='0.05'/></body>\n";
  }
  x << "</worldbody></mujoco>";
  return x.str();
}

struct World {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  bool has_digit = false;
  World() {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("bipednav_render_bench_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path digit = fs::path(BIPEDNAV_SOURCE_DIR) / "models" / "digit.xml";
    std::error_code ec;
    has_digit = fs::exists(digit) &&
                fs::copy_file(digit, dir / "digit.xml", fs::copy_options::overwrite_existing, ec);
    const fs::path scene = dir / "scene.xml";
    std::ofstream(scene) << SceneXml(has_digit);
    char err[1000] = {0};
    model = mj_loadXML(scene.c_str(), nullptr, err, sizeof(err));
    if (model == nullptr && has_digit) {  // Digit model not loadable: fall back to the stand-in
      has_digit = false;
      std::ofstream(scene) << SceneXml(false);
      model = mj_loadXML(scene.c_str(), nullptr, err, sizeof(err));
    }
    fs::remove_all(dir, ec);
    if (model == nullptr) {
      std::fprintf(stderr, "bench scene: %s\n", err);
      std::abort();
    }
    data = mj_makeData(model);
    mj_forward(model, data);
  }
  ~World() {
    mj_deleteData(data);
    mj_deleteModel(model);
  }
};

World& TheWorld() {
  static World w;
  return w;
}

// A navigation overlay of typical size: ~300 map cells, a path, a trajectory, goals, arrow.
OverlayScene TypicalOverlay() {
  OverlayScene o;
  CellLayer global;
  for (int k = 0; k < 20; ++k) {
    for (int i = -2; i <= 2; ++i) {
      for (int j = -2; j <= 2; ++j) {
        global.centers.emplace_back(-4.5 + 1.5 * (k % 7) + 0.1 * i, -3.5 + 2.3 * (k / 7) + 0.1 * j);
      }
    }
  }
  o.cells.push_back(global);
  Polyline path;
  for (int k = 0; k <= 60; ++k) path.points.emplace_back(-5.0 + 0.15 * k, 0.5 * std::sin(0.2 * k));
  o.polylines.push_back(path);
  Polyline teb = path;
  teb.points.resize(15);
  teb.color = kColorTebTrajectory;
  teb.z = 0.03;
  o.polylines.push_back(teb);
  Circle g1;
  g1.center = {5.0, 4.0};
  o.circles.push_back(g1);
  Circle g2 = g1;
  g2.center = {-5.0, 4.0};
  g2.color = kColorGoalBlue;
  o.circles.push_back(g2);
  Arrow odom;
  odom.origin = {0.1, 0.1};
  o.arrows.push_back(odom);
  return o;
}

CameraView ViewAt(std::int64_t frame) {
  CameraView v;
  v.lookat = Eigen::Vector3d(0.0, 0.0, 0.8);
  v.distance = 4.0;
  v.azimuth_deg = 0.5 * static_cast<double>(frame);
  v.elevation_deg = -25.0;
  return v;
}

std::unique_ptr<OffscreenRenderer> MakeRenderer(int w, int h, int quality) {
  RendererConfig config;
  config.width = w;
  config.height = h;
  if (quality == 1) config.quality.multisamples = 4;
  if (quality == 2) config.quality.shadows = true;
  if (quality == 3) config.reflections = true;
  if (quality == 4) {
    config.quality.geom_slices = 12;
    config.quality.geom_stacks = 6;
  }
  auto r = OffscreenRenderer::Create(*TheWorld().model, config);
  if (!r.ok()) std::abort();
  return std::move(r).value();
}

std::string VideoPath() {
  return (std::filesystem::temp_directory_path() /
          ("bipednav_render_bench_" + std::to_string(::getpid()) + ".mp4"))
      .string();
}

std::unique_ptr<VideoEncoder> MakeEncoder(int w, int h) {
  VideoEncoderConfig c;
  c.path = VideoPath();
  c.width = w;
  c.height = h;
  auto e = VideoEncoder::Create(c);
  if (!e.ok()) std::abort();
  return std::move(e).value();
}

// Process CPU time (all threads: llvmpipe rasterises and x264 encodes on worker threads), which
// is far less sensitive than wall time to other processes sharing the machine.
double ProcessCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void SetFps(benchmark::State& state, double cpu_start) {
  const double frames =
      static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
  state.counters["cpu_ms_per_frame"] = 1000.0 * (ProcessCpuSeconds() - cpu_start) / frames;
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Render(benchmark::State& state) {
  auto r = MakeRenderer(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 0);
  std::int64_t frame = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    auto img = r->Render(*TheWorld().data, ViewAt(frame++));
    benchmark::DoNotOptimize(img);
  }
  SetFps(state, cpu_start);
}

void BM_Encode(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  auto r = MakeRenderer(w, h, 0);
  const RgbImage frame_a = *r->Render(*TheWorld().data, ViewAt(0)).value();
  const RgbImage frame_b = *r->Render(*TheWorld().data, ViewAt(20)).value();
  auto e = MakeEncoder(w, h);
  std::int64_t frame = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    if (!e->PushFrame((frame++ / 15) % 2 == 0 ? frame_a : frame_b).ok()) std::abort();
  }
  e->Close();
  std::filesystem::remove(VideoPath());
  SetFps(state, cpu_start);
}

void BM_RenderEncode(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  auto r = MakeRenderer(w, h, 0);
  auto e = MakeEncoder(w, h);
  const OverlayScene overlay = TypicalOverlay();
  std::int64_t frame = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    const TextOverlay text = MakeStatusText(frame / 30.0, "FOLLOWING", 0.3, 0.05);
    auto img = r->Render(*TheWorld().data, ViewAt(frame++), overlay, text);
    if (!img.ok() || !e->PushFrame(**img).ok()) std::abort();
  }
  e->Close();
  std::filesystem::remove(VideoPath());
  state.counters["overlay_geoms"] = r->last_overlay_stats().geoms_added;
  state.counters["model_geoms"] = TheWorld().model->ngeom;
  state.counters["digit"] = TheWorld().has_digit ? 1 : 0;
  SetFps(state, cpu_start);
  if (const char* png = std::getenv("BIPEDNAV_RENDER_BENCH_PNG")) {
    WritePng(png + std::string("_") + std::to_string(w) + ".png",
             **r->Render(*TheWorld().data, ViewAt(0), overlay,
                         MakeStatusText(1.0, "FOLLOWING", 0.3, 0.05)));
  }
}

void BM_RenderOverlay(benchmark::State& state) {
  auto r = MakeRenderer(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 0);
  const OverlayScene overlay = TypicalOverlay();
  const bool with_text = state.range(2) != 0;
  std::int64_t frame = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    const TextOverlay text =
        with_text ? MakeStatusText(frame / 30.0, "FOLLOWING", 0.3, 0.05) : TextOverlay{};
    auto img = r->Render(*TheWorld().data, ViewAt(frame++), overlay, text);
    benchmark::DoNotOptimize(img);
  }
  SetFps(state, cpu_start);
}

void BM_RenderQuality(benchmark::State& state) {
  auto r = MakeRenderer(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                        static_cast<int>(state.range(2)));
  std::int64_t frame = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    auto img = r->Render(*TheWorld().data, ViewAt(frame++));
    benchmark::DoNotOptimize(img);
  }
  SetFps(state, cpu_start);
}

BENCHMARK(BM_Render)
    ->Args({1280, 720})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RenderOverlay)
    ->Args({1280, 720, 0})
    ->Args({1280, 720, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Encode)
    ->Args({1280, 720})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RenderEncode)
    ->Args({1280, 720})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RenderQuality)
    ->Args({640, 480, 0})
    ->Args({640, 480, 4})
    ->Args({640, 480, 1})
    ->Args({640, 480, 2})
    ->Args({640, 480, 3})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace bipednav::sim::render

BENCHMARK_MAIN();
