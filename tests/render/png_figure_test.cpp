// PNG round trip through libpng, figure-strip tiling, the legend's flow under the panels, row
// flipping and frame/snapshot clocks.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "sim/render/figure_decor.hpp"
#include "sim/render/figure_strip.hpp"
#include "sim/render/frame_clock.hpp"
#include "sim/render/png_io.hpp"
#include "sim/render/rgb_image.hpp"

namespace bipednav::sim::render {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("bipednav_png_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

RgbImage RandomImage(int w, int h, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  RgbImage img(w, h);
  for (auto& b : img.data) b = static_cast<std::uint8_t>(byte(rng));
  return img;
}

TEST(RenderPngTest, WrittenFileReadsBackIdentical) {
  const RgbImage img = RandomImage(37, 23, 1);  // odd sizes: no row padding assumptions
  const std::string path = TempPath("roundtrip.png");
  auto written = WritePng(path, img);
  ASSERT_TRUE(written.ok()) << written.error();
  auto read = ReadPng(path);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->width, 37);
  EXPECT_EQ(read->height, 23);
  EXPECT_EQ(read->data, img.data);
  std::filesystem::remove(path);
}

TEST(RenderPngTest, ErrorsNameTheFile) {
  auto bad = WritePng("/nonexistent_dir_bipednav/a.png", RgbImage(4, 4));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("/nonexistent_dir_bipednav/a.png"), std::string::npos);
  EXPECT_FALSE(WritePng(TempPath("empty.png"), RgbImage()).ok());
  const std::string not_png = TempPath("not.png");
  std::FILE* f = std::fopen(not_png.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs("definitely not a png", f);
  std::fclose(f);
  EXPECT_FALSE(ReadPng(not_png).ok());
  std::filesystem::remove(not_png);
}

TEST(RenderFigureStripTest, PanelsAreTiledInReadingOrderWithGaps) {
  std::vector<RgbImage> panels = {RgbImage(10, 6, {255, 0, 0}), RgbImage(10, 6, {0, 255, 0}),
                                  RgbImage(8, 4, {0, 0, 255})};
  FigureStripConfig config;
  config.gap_px = 2;
  config.background = {255, 255, 255};
  auto strip = ComposeFigureStrip(panels, config);
  ASSERT_TRUE(strip.ok()) << strip.error();
  EXPECT_EQ(strip->width, 3 * 10 + 4 * 2);
  EXPECT_EQ(strip->height, 6 + 2 * 2);
  using C = std::array<std::uint8_t, 3>;
  EXPECT_EQ(strip->At(0, 0), (C{255, 255, 255}));
  EXPECT_EQ(strip->At(2, 2), (C{255, 0, 0}));
  EXPECT_EQ(strip->At(11, 7), (C{255, 0, 0}));
  EXPECT_EQ(strip->At(12, 5), (C{255, 255, 255}));  // gap
  EXPECT_EQ(strip->At(14, 2), (C{0, 255, 0}));
  // The smaller third panel is centred in its 10×6 cell: x 27..34, y 3..6.
  EXPECT_EQ(strip->At(26, 3), (C{255, 255, 255}));
  EXPECT_EQ(strip->At(27, 3), (C{0, 0, 255}));
  EXPECT_EQ(strip->At(34, 6), (C{0, 0, 255}));
  EXPECT_EQ(strip->At(30, 2), (C{255, 255, 255}));

  config.columns = 2;  // two rows
  auto grid = ComposeFigureStrip(panels, config);
  ASSERT_TRUE(grid.ok());
  EXPECT_EQ(grid->width, 2 * 10 + 3 * 2);
  EXPECT_EQ(grid->height, 2 * 6 + 3 * 2);
  EXPECT_EQ(grid->At(2 + 1 + 1, 2 + 6 + 2 + 1 + 1), (C{0, 0, 255}));

  const std::string path = TempPath("strip.png");
  ASSERT_TRUE(WriteFigureStrip(path, panels, config).ok());
  auto back = ReadPng(path);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->data, grid->data);
  std::filesystem::remove(path);
  EXPECT_FALSE(ComposeFigureStrip({}).ok());
}

TEST(RenderLegendTest, FlowsThroughTheFirstRowOfEveryAreaThenWrapsNeverCrossingAnEdge) {
  TextMetrics metrics;
  metrics.line_height = 10;
  metrics.char_width.fill(10);
  std::vector<LegendEntry> entries;
  for (int k = 0; k < 7; ++k) entries.push_back({LegendMark::kLine, {}, "item" + std::to_string(k)});
  // Each entry takes 100 px (swatch, gaps and five 10 px characters): three fit in 320 px.
  const int area_width = 320;
  int height = 0;
  const std::vector<ImageDecor> areas = Legend(entries, area_width, 2, metrics, &height);
  ASSERT_EQ(areas.size(), 2u);
  const auto labels = [](const ImageDecor& d) {
    std::vector<std::string> out;
    for (const DecorText& t : d.texts) out.push_back(t.text);
    return out;
  };
  EXPECT_EQ(labels(areas[0]), (std::vector<std::string>{"item0", "item1", "item2", "item6"}));
  EXPECT_EQ(labels(areas[1]), (std::vector<std::string>{"item3", "item4", "item5"}));
  EXPECT_EQ(areas[0].texts[0].y, areas[1].texts[0].y);  // the first row runs through both areas
  EXPECT_GT(areas[0].texts[3].y, areas[0].texts[2].y);  // then the second row starts in the first
  EXPECT_GE(height, areas[0].texts[3].y + metrics.line_height);
  for (const ImageDecor& d : areas) {
    for (const DecorText& t : d.texts) {
      EXPECT_GE(t.x, 0);
      EXPECT_LE(t.x + metrics.Width(t.text), area_width) << t.text;
    }
    for (const DecorRect& r : d.rects) {
      EXPECT_GE(r.x, 0);
      EXPECT_LE(r.x + r.width, area_width);
    }
  }
  // One area: plain wrapping, three to a row.
  const std::vector<ImageDecor> one = Legend(entries, area_width, 1, metrics, &height);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].texts[2].y, one[0].texts[0].y);
  EXPECT_GT(one[0].texts[3].y, one[0].texts[2].y);
  EXPECT_GT(one[0].texts[6].y, one[0].texts[5].y);
}

TEST(RenderRgbImageTest, FlipRowsReversesRowOrder) {
  RgbImage img = RandomImage(5, 4, 2);
  const RgbImage original = img;
  FlipRowsInPlace(img.data.data(), img.width, img.height);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 5; ++x) EXPECT_EQ(img.At(x, y), original.At(x, 3 - y));
  }
}

TEST(RenderFrameClockTest, FramesFollowSimTime) {
  auto clock = FrameClock::Create(30.0);
  ASSERT_TRUE(clock.ok());
  int total = 0;
  // 10 s of 1 ms physics steps: frames at k/30 for k = 0..300.
  for (int step = 0; step <= 10000; ++step) total += clock->Take(step * 0.001);
  EXPECT_EQ(total, 301);
  // Coarse steps yield several frames at once.
  auto coarse = FrameClock::Create(30.0);
  EXPECT_EQ(coarse->Take(0.0), 1);
  EXPECT_EQ(coarse->Take(0.1), 3);
  EXPECT_EQ(coarse->Take(0.1), 0);
  EXPECT_FALSE(FrameClock::Create(0.0).ok());
}

TEST(RenderSnapshotScheduleTest, EachTimeIsTakenOnce) {
  auto s = SnapshotSchedule::Create({6.0, 0.0, 12.0});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->Take(0.0), 1);
  EXPECT_EQ(s->Take(5.9), 0);
  EXPECT_EQ(s->Take(13.0), 2);
  EXPECT_TRUE(s->done());
  EXPECT_FALSE(SnapshotSchedule::Create({-1.0}).ok());
}

}  // namespace
}  // namespace bipednav::sim::render
