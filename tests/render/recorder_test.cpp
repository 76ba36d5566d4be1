// The --video / --figure pipelines in a closed physics loop on the tiny world: frame counts
// follow sim time, the simulation evolves bit-for-bit the same with and without recording, and
// the written files decode / read back.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <vector>

#include "sim/render/figure_recorder.hpp"
#include "sim/render/png_io.hpp"
#include "sim/render/video_probe.hpp"
#include "sim/render/video_recorder.hpp"
#include "tests/render/test_scene.hpp"

namespace bipednav::sim::render {
namespace {

using testing::DataPtr;
using testing::LoadMjcf;
using testing::ModelPtr;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("bipednav_rec_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// Tiny world with the ball thrown sideways so the state keeps changing.
struct Sim {
  ModelPtr model;
  DataPtr data;
  explicit Sim(double timestep) {
    std::string error;
    model = LoadMjcf(testing::TinyWorldXml(), &error);
    model->opt.timestep = timestep;
    data.reset(mj_makeData(model.get()));
    data->qvel[0] = 0.8;  // ball: x velocity
    data->qvel[1] = -0.3;
    mj_forward(model.get(), data.get());
  }
};

OverlayScene BallTrail(const mjData& d) {
  OverlayScene o;
  Polyline trail;
  trail.points = {{1.5, 1.0}, {d.qpos[0], d.qpos[1]}};
  o.polylines.push_back(trail);
  return o;
}

VideoRecorderConfig SmallVideo(const std::string& path) {
  VideoRecorderConfig c;
  c.path = path;
  c.width = 320;
  c.height = 240;
  c.fps = 30;
  c.target_body = "ball";
  c.encoder.threads = 1;
  return c;
}

TEST(RenderVideoRecorderTest, FrameCountFollowsSimTimeAndSimulationIsUnchanged) {
  const std::string path = TempPath("loop.mp4");
  Sim recorded(0.002);
  Sim plain(0.002);
  {
    auto rec = VideoRecorder::Create(*recorded.model, SmallVideo(path));
    ASSERT_TRUE(rec.ok()) << rec.error();
    for (int step = 0; step < 500; ++step) {
      if ((*rec)->FrameDue(recorded.data->time)) {
        auto n = (*rec)->Capture(*recorded.data, BallTrail(*recorded.data),
                                 MakeStatusText(recorded.data->time, "TEST", 0.0, 0.0));
        ASSERT_TRUE(n.ok()) << n.error();
        EXPECT_EQ(n.value(), 1);
      }
      mj_step(recorded.model.get(), recorded.data.get());
      mj_step(plain.model.get(), plain.data.get());
    }
    ASSERT_TRUE((*rec)->Capture(*recorded.data).ok());  // t = 1.0 s: frame 30
    EXPECT_EQ((*rec)->frames_written(), 31);
    ASSERT_TRUE((*rec)->Close().ok());
  }
  const int nq = recorded.model->nq;
  EXPECT_EQ(0, std::memcmp(recorded.data->qpos, plain.data->qpos, sizeof(mjtNum) * nq));
  EXPECT_EQ(
      0, std::memcmp(recorded.data->qvel, plain.data->qvel, sizeof(mjtNum) * recorded.model->nv));
  auto probed = ProbeVideo(path, true);
  ASSERT_TRUE(probed.ok()) << probed.error();
  const VideoInfo& probe = *probed;
  EXPECT_EQ(probe.frames, 31);
  EXPECT_EQ(probe.width, 320);
  EXPECT_EQ(probe.height, 240);
  std::filesystem::remove(path);
}

TEST(RenderVideoRecorderTest, CoarseStepsRepeatFramesToKeepVideoTimeEqualToSimTime) {
  const std::string path = TempPath("coarse.mp4");
  Sim sim(0.1);
  VideoRecorderConfig config = SmallVideo(path);
  config.camera = CameraMode::kTopDown;
  config.top_down_bounds = {{-2.0, -2.0}, {3.0, 2.0}};
  auto rec = VideoRecorder::Create(*sim.model, config);
  ASSERT_TRUE(rec.ok()) << rec.error();
  int pushed = 0;
  for (int step = 0; step <= 10; ++step) {  // t = 0, 0.1, …, 1.0
    auto n = (*rec)->Capture(*sim.data);
    ASSERT_TRUE(n.ok());
    pushed += n.value();
    mj_step(sim.model.get(), sim.data.get());
  }
  EXPECT_EQ(pushed, 31);
  ASSERT_TRUE((*rec)->Close().ok());
  auto probed = ProbeVideo(path);
  ASSERT_TRUE(probed.ok()) << probed.error();
  EXPECT_EQ(probed->frames, 31);
  EXPECT_NEAR(probed->fps, 30.0, 1e-6);
  std::filesystem::remove(path);
}

TEST(RenderVideoRecorderTest, RejectsUnknownTargetAndBadBounds) {
  Sim sim(0.002);
  VideoRecorderConfig config = SmallVideo(TempPath("never.mp4"));
  config.target_body = "no_such_body";
  EXPECT_FALSE(VideoRecorder::Create(*sim.model, config).ok());
  config = SmallVideo(TempPath("never.mp4"));
  config.camera = CameraMode::kTopDown;
  config.top_down_bounds = {{1.0, 1.0}, {1.0, 2.0}};
  EXPECT_FALSE(VideoRecorder::Create(*sim.model, config).ok());
  EXPECT_FALSE(std::filesystem::exists(TempPath("never.mp4")));
}

TEST(RenderFigureRecorderTest, PanelsAtRequestedTimesPlusFinalStateWhenTheRunEndsEarly) {
  const std::string path = TempPath("strip.png");
  Sim sim(0.002);
  FigureRecorderConfig config;
  config.path = path;
  config.times_s = {0.5, 0.0, 5.0};  // 5.0 s is never reached
  config.panel = {160 * 120, 64, 400};
  config.bounds = {{-2.0, -2.0}, {3.0, 2.0}};
  config.strip.gap_px = 4;
  config.strip.columns = 3;
  auto fig = FigureRecorder::Create(*sim.model, config);
  ASSERT_TRUE(fig.ok()) << fig.error();
  for (int step = 0; step < 500; ++step) {
    if ((*fig)->SnapshotDue(sim.data->time)) {
      ASSERT_TRUE((*fig)->Capture(*sim.data, BallTrail(*sim.data)).ok());
    }
    mj_step(sim.model.get(), sim.data.get());
  }
  EXPECT_EQ((*fig)->panels(), 2);
  ASSERT_TRUE((*fig)->Finish(*sim.data).ok());
  EXPECT_EQ((*fig)->panels(), 3);
  auto png = ReadPng(path);
  ASSERT_TRUE(png.ok()) << png.error();
  const int w = (*fig)->panel_width(), h = (*fig)->panel_height();
  // The world area follows the framed world's aspect (5.6 m x 4.6 m with the margins); the
  // label and scale-bar bands come on top.
  EXPECT_NEAR(static_cast<double>(w) / (h - (*fig)->top_band_px() - (*fig)->bottom_band_px()), 5.6 / 4.6, 0.03);
  EXPECT_EQ(png->width, 3 * w + 4 * 4);
  EXPECT_EQ(png->height, h + 2 * 4);
  // The ball moved between the first and the last panel: the panels differ.
  int differing = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      differing += png->At(4 + x, 4 + y) != png->At(4 + 2 * (w + 4) + x, 4 + y);
    }
  }
  EXPECT_GT(differing, 50);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace bipednav::sim::render
