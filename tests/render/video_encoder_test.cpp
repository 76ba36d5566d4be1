// Video encoding, checked by decoding the files back with libavformat/libavcodec: size, frame
// count, colours, the MPEG-4 fallback, and files left by runs that never reached Close().
#include "sim/render/video_encoder.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "sim/render/video_probe.hpp"

namespace bipednav::sim::render {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("bipednav_render_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// Frame k: a solid colour that changes every 10 frames (red, green, blue).
RgbImage ColourFrame(int k, int w = 320, int h = 240) {
  const int phase = (k / 10) % 3;
  return RgbImage(w, h,
                  {static_cast<std::uint8_t>(phase == 0 ? 200 : 30),
                   static_cast<std::uint8_t>(phase == 1 ? 200 : 30),
                   static_cast<std::uint8_t>(phase == 2 ? 200 : 30)});
}

VideoEncoderConfig SmallConfig(const std::string& path) {
  VideoEncoderConfig c;
  c.path = path;
  c.width = 320;
  c.height = 240;
  c.fps = 30;
  c.threads = 1;
  return c;
}

void ExpectColoursMatch(const VideoInfo& probe) {
  for (int k = 0; k < probe.frames; ++k) {
    const auto want = ColourFrame(k).At(160, 120);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(probe.center_rgb[static_cast<std::size_t>(k)][c], want[c], 16)
          << "frame " << k << " channel " << c;
    }
  }
}

TEST(RenderVideoEncoderTest, EncodesH264ThatDecodesWithSizeAndFrameCount) {
  const std::string path = TempPath("h264.mp4");
  auto enc = VideoEncoder::Create(SmallConfig(path));
  ASSERT_TRUE(enc.ok()) << enc.error();
  EXPECT_EQ((*enc)->codec_name(), "libx264");
  EXPECT_FALSE((*enc)->fell_back());
  for (int k = 0; k < 30; ++k) ASSERT_TRUE((*enc)->PushFrame(ColourFrame(k)).ok());
  EXPECT_EQ((*enc)->frames_written(), 30);
  ASSERT_TRUE((*enc)->Close().ok());
  EXPECT_TRUE((*enc)->Close().ok());  // idempotent
  EXPECT_FALSE((*enc)->PushFrame(ColourFrame(0)).ok());
  auto probed = ProbeVideo(path, true);
  ASSERT_TRUE(probed.ok()) << probed.error();
  const VideoInfo& probe = *probed;
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.width, 320);
  EXPECT_EQ(probe.height, 240);
  EXPECT_EQ(probe.frames, 30);
  ExpectColoursMatch(probe);
  std::filesystem::remove(path);
}

TEST(RenderVideoEncoderTest, Mpeg4FallbackDecodes) {
  const std::string path = TempPath("mpeg4.mp4");
  VideoEncoderConfig config = SmallConfig(path);
  config.codec = "mpeg4";
  auto enc = VideoEncoder::Create(config);
  ASSERT_TRUE(enc.ok()) << enc.error();
  EXPECT_EQ((*enc)->codec_name(), "mpeg4");
  for (int k = 0; k < 30; ++k) ASSERT_TRUE((*enc)->PushFrame(ColourFrame(k)).ok());
  ASSERT_TRUE((*enc)->Close().ok());
  auto probed = ProbeVideo(path, true);
  ASSERT_TRUE(probed.ok()) << probed.error();
  const VideoInfo& probe = *probed;
  EXPECT_EQ(probe.codec, "mpeg4");
  EXPECT_EQ(probe.frames, 30);
  ExpectColoursMatch(probe);
  std::filesystem::remove(path);
}

TEST(RenderVideoEncoderTest, DestroyedWithoutCloseStillDecodes) {
  const std::string path = TempPath("abandoned.mp4");
  {
    auto enc = VideoEncoder::Create(SmallConfig(path));
    ASSERT_TRUE(enc.ok()) << enc.error();
    for (int k = 0; k < 30; ++k) ASSERT_TRUE((*enc)->PushFrame(ColourFrame(k)).ok());
  }  // a failed run unwinding: no Close()
  auto probed = ProbeVideo(path, true);
  ASSERT_TRUE(probed.ok()) << probed.error();
  const VideoInfo& probe = *probed;
  EXPECT_EQ(probe.frames, 30);
  EXPECT_EQ(probe.width, 320);
  std::filesystem::remove(path);
}

TEST(RenderVideoEncoderTest, ProcessDeathKeepsCompletedFragments) {
  const std::string path = TempPath("killed.mp4");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    VideoEncoderConfig config = SmallConfig(path);
    config.keyframe_interval = 10;
    auto enc = VideoEncoder::Create(config);
    if (!enc.ok()) std::_Exit(2);
    for (int k = 0; k < 45; ++k) {
      if (!(*enc)->PushFrame(ColourFrame(k)).ok()) std::_Exit(3);
    }
    std::_Exit(0);  // dies: no destructor, no Close(), no stdio flush
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  auto probed = ProbeVideo(path, true);
  ASSERT_TRUE(probed.ok()) << probed.error();
  const VideoInfo& probe = *probed;
  EXPECT_EQ(probe.width, 320);
  EXPECT_GE(probe.frames, 30);  // fragments closed by the keyframes at 10, 20, 30, 40
  EXPECT_LE(probe.frames, 45);
  ExpectColoursMatch(probe);
  std::filesystem::remove(path);
}

TEST(RenderVideoEncoderTest, FramesOfAnotherSizeAreScaled) {
  const std::string path = TempPath("scaled.mp4");
  auto enc = VideoEncoder::Create(SmallConfig(path));
  ASSERT_TRUE(enc.ok()) << enc.error();
  for (int k = 0; k < 5; ++k) ASSERT_TRUE((*enc)->PushFrame(ColourFrame(k, 640, 480)).ok());
  ASSERT_TRUE((*enc)->Close().ok());
  auto probed = ProbeVideo(path, true);
  ASSERT_TRUE(probed.ok()) << probed.error();
  const VideoInfo& probe = *probed;
  EXPECT_EQ(probe.frames, 5);
  EXPECT_EQ(probe.width, 320);
  EXPECT_EQ(probe.height, 240);
  std::filesystem::remove(path);
}

TEST(RenderVideoEncoderTest, ProbeRejectsMissingAndNonVideoFiles) {
  EXPECT_FALSE(ProbeVideo(TempPath("missing.mp4")).ok());
  const std::string junk = TempPath("junk.mp4");
  std::FILE* f = std::fopen(junk.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs("not a video at all", f);
  std::fclose(f);
  EXPECT_FALSE(ProbeVideo(junk).ok());
  std::filesystem::remove(junk);
}

TEST(RenderVideoEncoderTest, RejectsBadConfig) {
  VideoEncoderConfig c = SmallConfig(TempPath("bad.mp4"));
  c.width = 321;
  EXPECT_FALSE(VideoEncoder::Create(c).ok());
  c = SmallConfig("");
  EXPECT_FALSE(VideoEncoder::Create(c).ok());
  c = SmallConfig(TempPath("bad.mp4"));
  c.codec = "vp9";
  EXPECT_FALSE(VideoEncoder::Create(c).ok());
  c = SmallConfig(TempPath("bad.mp4"));
  c.fps = 0;
  EXPECT_FALSE(VideoEncoder::Create(c).ok());
  c = SmallConfig("/nonexistent_dir_bipednav/x.mp4");
  auto enc = VideoEncoder::Create(c);
  ASSERT_FALSE(enc.ok());
  EXPECT_NE(enc.error().find("/nonexistent_dir_bipednav/x.mp4"), std::string::npos);
}

}  // namespace
}  // namespace bipednav::sim::render
