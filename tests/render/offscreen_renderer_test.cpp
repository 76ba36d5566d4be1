// Offscreen rendering through OSMesa: objects and overlays appear where an independent pinhole
// projection puts them, rendering leaves the simulation untouched, sizes above the model's
// default offscreen buffer work.
#include "sim/render/offscreen_renderer.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "tests/render/test_scene.hpp"

namespace bipednav::sim::render {
namespace {

using testing::DataPtr;
using testing::LoadMjcf;
using testing::ModelPtr;
using testing::Project;
using testing::TinyWorldXml;

constexpr int kW = 320;
constexpr int kH = 240;

struct Rgb {
  int r, g, b;
};

Rgb PixelAt(const RgbImage& img, const Eigen::Vector2d& px) {
  const auto c = img.At(static_cast<int>(px.x()), static_cast<int>(px.y()));
  return {c[0], c[1], c[2]};
}

bool IsRed(Rgb c) { return c.r > 100 && c.r > 2 * c.g + 20 && c.r > 2 * c.b + 20; }
bool IsGreen(Rgb c) { return c.g > 100 && c.g > 2 * c.r + 20 && c.g > 2 * c.b + 20; }
bool IsBlue(Rgb c) { return c.b > 100 && c.b > 2 * c.r + 20 && c.b > 2 * c.g + 20; }
bool IsMagenta(Rgb c) { return c.r > 100 && c.b > 100 && c.g * 2 + 20 < std::min(c.r, c.b); }
bool IsGrey(Rgb c) { return std::abs(c.r - c.g) < 12 && std::abs(c.g - c.b) < 12 && c.r > 30; }

class RenderOffscreenTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    model_ = LoadMjcf(TinyWorldXml(), &error);
    ASSERT_TRUE(model_) << error;
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    RendererConfig config;
    config.width = kW;
    config.height = kH;
    config.font_scale = mjFONTSCALE_100;
    auto r = OffscreenRenderer::Create(*model_, config);
    ASSERT_TRUE(r.ok()) << r.error();
    renderer_ = std::move(r).value();
  }

  std::optional<Eigen::Vector2d> ProjectFor(const CameraView& v, const Eigen::Vector3d& p) const {
    return Project(p, v.lookat, v.distance, v.azimuth_deg, v.elevation_deg, renderer_->fovy_deg(),
                   kW, kH);
  }

  const RgbImage& RenderOk(const CameraView& v, const OverlayScene& overlay = {},
                           const TextOverlay& text = {}) {
    auto img = renderer_->Render(*data_, v, overlay, text);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error());
    return *img.value();
  }

  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<OffscreenRenderer> renderer_;
};

CameraView ObliqueView() {
  CameraView v;
  v.lookat = Eigen::Vector3d(0.5, 0.3, 0.2);
  v.distance = 5.0;
  v.azimuth_deg = 35.0;
  v.elevation_deg = -30.0;
  return v;
}

TEST_F(RenderOffscreenTest, ObjectsAppearWhereTheyProject) {
  const CameraView v = ObliqueView();
  const RgbImage& img = RenderOk(v);
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  const auto box = ProjectFor(v, {0.0, 0.0, 0.3});
  const auto ball = ProjectFor(v, {1.5, 1.0, 0.25});
  const auto floor = ProjectFor(v, {-0.5, 1.8, 0.0});
  ASSERT_TRUE(box && ball && floor);
  EXPECT_TRUE(IsRed(PixelAt(img, *box)));
  EXPECT_TRUE(IsBlue(PixelAt(img, *ball)));
  EXPECT_TRUE(IsGrey(PixelAt(img, *floor)));
  // A point just beside the box's silhouette is floor, not box.
  const auto beside = ProjectFor(v, {0.0, -0.9, 0.0});
  ASSERT_TRUE(beside);
  EXPECT_FALSE(IsRed(PixelAt(img, *beside)));
}

TEST_F(RenderOffscreenTest, TopDownViewPutsWorldXRightAndYUp) {
  auto v = TopDownView({{-2.0, -2.0}, {2.0, 2.0}}, static_cast<double>(kW) / kH,
                       renderer_->fovy_deg(), 0.0);
  ASSERT_TRUE(v.ok()) << v.error();
  const RgbImage& img = RenderOk(*v);
  const auto box_top = ProjectFor(*v, {0.0, 0.0, 0.6});
  const auto ball_top = ProjectFor(*v, {1.5, 1.0, 0.5});
  ASSERT_TRUE(box_top && ball_top);
  EXPECT_NEAR(box_top->x(), kW / 2.0, 1.0);
  EXPECT_NEAR(box_top->y(), kH / 2.0, 1.0);
  EXPECT_GT(ball_top->x(), kW / 2.0);  // +x is to the right
  EXPECT_LT(ball_top->y(), kH / 2.0);  // +y is up
  EXPECT_TRUE(IsRed(PixelAt(img, *box_top)));
  EXPECT_TRUE(IsBlue(PixelAt(img, *ball_top)));
}

TEST_F(RenderOffscreenTest, OverlayShapesAppearWhereTheyProject) {
  auto v = TopDownView({{-2.0, -2.0}, {2.0, 2.0}}, static_cast<double>(kW) / kH,
                       renderer_->fovy_deg(), 0.0);
  ASSERT_TRUE(v.ok());
  OverlayScene overlay;
  CellLayer cells;
  cells.cell_size = 0.1;
  cells.color = {1.0F, 0.0F, 1.0F, 1.0F};
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) cells.centers.emplace_back(-1.2 + 0.1 * i, -1.2 + 0.1 * j);
  }
  overlay.cells.push_back(cells);
  Polyline path;
  path.points = {{-1.5, 1.5}, {0.0, 1.5}, {0.0, 1.8}};
  path.width = 0.08;
  path.color = {0.0F, 1.0F, 0.0F, 1.0F};
  overlay.polylines.push_back(path);
  const Eigen::Vector3d cells_center(-1.0, -1.0, 0.005);
  const Eigen::Vector3d path_mid(-0.75, 1.5, 0.02);

  const RgbImage before = RenderOk(*v);  // copy: the next Render overwrites it
  const RgbImage& after = RenderOk(*v, overlay);
  const auto pc = ProjectFor(*v, cells_center);
  const auto pp = ProjectFor(*v, path_mid);
  ASSERT_TRUE(pc && pp);
  EXPECT_TRUE(IsGrey(PixelAt(before, *pc)));
  EXPECT_TRUE(IsMagenta(PixelAt(after, *pc)));
  EXPECT_TRUE(IsGrey(PixelAt(before, *pp)));
  EXPECT_TRUE(IsGreen(PixelAt(after, *pp)));
  // Outside the cell block (0.3 m away) the floor stays grey.
  const auto outside = ProjectFor(*v, {-1.0, -0.6, 0.0});
  ASSERT_TRUE(outside);
  EXPECT_TRUE(IsGrey(PixelAt(after, *outside)));
  EXPECT_EQ(renderer_->last_overlay_stats().geoms_added, 5 + 2);  // 5 row runs + 2 segments
  EXPECT_EQ(renderer_->last_overlay_stats().geoms_dropped, 0);
}

TEST_F(RenderOffscreenTest, RingGoalIsHollowAndArrowPointsAlongYaw) {
  auto v = TopDownView({{-2.0, -2.0}, {2.0, 2.0}}, static_cast<double>(kW) / kH,
                       renderer_->fovy_deg(), 0.0);
  ASSERT_TRUE(v.ok());
  OverlayScene overlay;
  Circle goal;
  goal.center = {-1.2, 1.2};
  goal.radius = 0.4;
  goal.line_width = 0.08;
  goal.color = {0.0F, 1.0F, 0.0F, 1.0F};
  overlay.circles.push_back(goal);
  Arrow arrow;
  arrow.origin = {0.8, -1.2};
  arrow.yaw = 0.0;
  arrow.length = 0.8;
  arrow.width = 0.1;
  arrow.color = {1.0F, 0.0F, 1.0F, 1.0F};
  overlay.arrows.push_back(arrow);
  const RgbImage& img = RenderOk(*v, overlay);
  const auto ring = ProjectFor(*v, {-1.2 + 0.4, 1.2, 0.01});
  const auto center = ProjectFor(*v, {-1.2, 1.2, 0.0});
  const auto shaft = ProjectFor(*v, {0.8 + 0.25, -1.2, 0.05});
  const auto side = ProjectFor(*v, {0.8 + 0.25, -0.8, 0.0});
  ASSERT_TRUE(ring && center && shaft && side);
  EXPECT_TRUE(IsGreen(PixelAt(img, *ring)));
  EXPECT_TRUE(IsGrey(PixelAt(img, *center)));
  EXPECT_TRUE(IsMagenta(PixelAt(img, *shaft)));
  EXPECT_TRUE(IsGrey(PixelAt(img, *side)));
}

TEST_F(RenderOffscreenTest, OverlayCapDropsAndCounts) {
  RendererConfig config;
  config.width = kW;
  config.height = kH;
  config.max_overlay_geoms = 4;
  auto capped = OffscreenRenderer::Create(*model_, config);
  ASSERT_TRUE(capped.ok()) << capped.error();
  OverlayScene overlay;
  for (int i = 0; i < 10; ++i) {
    Arrow a;
    a.origin = {0.1 * i, 0.0};
    overlay.arrows.push_back(a);
  }
  ASSERT_TRUE((*capped)->Render(*data_, ObliqueView(), overlay).ok());
  EXPECT_EQ((*capped)->last_overlay_stats().geoms_added, 4);
  EXPECT_EQ((*capped)->last_overlay_stats().geoms_dropped, 6);
}

TEST_F(RenderOffscreenTest, RenderingNeverChangesTheSimulation) {
  data_->qvel[0] = 0.3;  // a non-trivial state
  mj_forward(model_.get(), data_.get());
  const int offwidth = model_->vis.global.offwidth;
  std::vector<unsigned char> buffer(
      static_cast<const unsigned char*>(data_->buffer),
      static_cast<const unsigned char*>(data_->buffer) + data_->nbuffer);
  const double time = data_->time;
  OverlayScene overlay;
  overlay.arrows.push_back(Arrow{});
  RenderOk(ObliqueView(), overlay, MakeStatusText(1.0, "TEST", 0.1, 0.2));
  EXPECT_EQ(0, std::memcmp(buffer.data(), data_->buffer, buffer.size()));
  EXPECT_EQ(time, data_->time);
  EXPECT_EQ(offwidth, model_->vis.global.offwidth);
}

TEST_F(RenderOffscreenTest, ConfiguredFieldOfViewIsUsedForProjection) {
  RendererConfig config;
  config.width = kW;
  config.height = kH;
  config.fovy_deg = 15.0;
  auto narrow = OffscreenRenderer::Create(*model_, config);
  ASSERT_TRUE(narrow.ok()) << narrow.error();
  EXPECT_DOUBLE_EQ((*narrow)->fovy_deg(), 15.0);
  auto v = TopDownView({{-2.0, -2.0}, {2.0, 2.0}}, (*narrow)->aspect(), 15.0, 0.0);
  ASSERT_TRUE(v.ok());
  auto img = (*narrow)->Render(*data_, *v);
  ASSERT_TRUE(img.ok());
  const auto ball = Project({1.5, 1.0, 0.5}, v->lookat, v->distance, v->azimuth_deg,
                            v->elevation_deg, 15.0, kW, kH);
  ASSERT_TRUE(ball);
  EXPECT_TRUE(IsBlue(PixelAt(**img, *ball)));
  config.fovy_deg = 180.0;
  EXPECT_FALSE(OffscreenRenderer::Create(*model_, config).ok());
}

TEST_F(RenderOffscreenTest, SyncModelPicksUpAppearanceChanges) {
  const CameraView v = ObliqueView();
  const auto box = ProjectFor(v, {0.0, 0.0, 0.3});
  ASSERT_TRUE(box);
  const int geom = mj_name2id(model_.get(), mjOBJ_GEOM, "box");
  ASSERT_GE(geom, 0);
  model_->geom_rgba[4 * geom + 0] = 0.0F;  // the simulation recolours the box green
  model_->geom_rgba[4 * geom + 1] = 1.0F;
  EXPECT_TRUE(IsRed(PixelAt(RenderOk(v), *box)));  // the renderer's copy is unchanged
  ASSERT_TRUE(renderer_->SyncModel(*model_).ok());
  EXPECT_TRUE(IsGreen(PixelAt(RenderOk(v), *box)));
  std::string error;
  ModelPtr other = LoadMjcf("<mujoco><worldbody/></mujoco>", &error);
  ASSERT_TRUE(other) << error;
  EXPECT_FALSE(renderer_->SyncModel(*other).ok());
}

TEST_F(RenderOffscreenTest, TextOverlayDrawsInTheTopLeftCorner) {
  const RgbImage plain = RenderOk(ObliqueView());
  const RgbImage& text = RenderOk(ObliqueView(), {}, MakeStatusText(12.3, "FOLLOWING", 0.3, -0.1));
  int changed_top_left = 0;
  int changed_bottom_right = 0;
  for (int y = 0; y < kH / 4; ++y) {
    for (int x = 0; x < kW / 2; ++x) {
      changed_top_left += plain.At(x, y) != text.At(x, y);
      changed_bottom_right += plain.At(kW - 1 - x, kH - 1 - y) != text.At(kW - 1 - x, kH - 1 - y);
    }
  }
  EXPECT_GT(changed_top_left, 100);
  EXPECT_EQ(changed_bottom_right, 0);
}

TEST_F(RenderOffscreenTest, FramesLargerThanTheModelDefaultBufferWork) {
  ASSERT_EQ(model_->vis.global.offwidth, 640);
  RendererConfig config;
  config.width = 800;
  config.height = 500;
  auto big = OffscreenRenderer::Create(*model_, config);
  ASSERT_TRUE(big.ok()) << big.error();
  const CameraView v = ObliqueView();
  auto img = (*big)->Render(*data_, v);
  ASSERT_TRUE(img.ok());
  ASSERT_EQ((*img)->width, 800);
  const auto box = Project({0.0, 0.0, 0.3}, v.lookat, v.distance, v.azimuth_deg, v.elevation_deg,
                           (*big)->fovy_deg(), 800, 500);
  ASSERT_TRUE(box);
  EXPECT_TRUE(IsRed(PixelAt(**img, *box)));
  // The renderer in the fixture still works after another context was made current.
  EXPECT_TRUE(IsRed(PixelAt(RenderOk(v), *ProjectFor(v, {0.0, 0.0, 0.3}))));
}

TEST_F(RenderOffscreenTest, RejectsDataOfAnotherModelAndBadConfig) {
  std::string error;
  ModelPtr other =
      LoadMjcf("<mujoco><worldbody><geom type='sphere' size='1'/></worldbody></mujoco>", &error);
  ASSERT_TRUE(other) << error;
  DataPtr other_data(mj_makeData(other.get()));
  EXPECT_FALSE(renderer_->Render(*other_data, ObliqueView()).ok());
  RendererConfig bad;
  bad.width = 0;
  EXPECT_FALSE(OffscreenRenderer::Create(*model_, bad).ok());
  bad = RendererConfig{};
  bad.font_scale = 120;
  EXPECT_FALSE(OffscreenRenderer::Create(*model_, bad).ok());
}

TEST(RenderOffscreenModelTest, EnsureOffscreenSizeOnlyGrows) {
  std::string error;
  ModelPtr m = LoadMjcf(TinyWorldXml(), &error);
  ASSERT_TRUE(m) << error;
  EnsureOffscreenSize(m.get(), 1280, 400);
  EXPECT_EQ(m->vis.global.offwidth, 1280);
  EXPECT_EQ(m->vis.global.offheight, 480);
  PrepareOffscreenModel(m.get(), 100, 100, OffscreenQuality{});
  EXPECT_EQ(m->vis.global.offwidth, 1280);
  EXPECT_EQ(m->vis.quality.offsamples, 0);
  EXPECT_EQ(m->vis.quality.shadowsize, 0);
  EXPECT_GE(m->vis.map.zfar * m->stat.extent, 199.0);
}

}  // namespace
}  // namespace bipednav::sim::render
