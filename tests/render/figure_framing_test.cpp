// Figures frame the whole scenario (issue 19): for every repository scenario, the start, every
// goal and the final pose project inside every panel's world area (clear of the label and
// scale-bar bands). Two projections stand as truth, neither the framing code's own maths: the
// OpenGL camera MuJoCo builds for the panel (mjv_updateScene's scn.camera frustum, eyes averaged) and the
// independent pinhole of test_scene.hpp; and the goal rings are looked for in the PNG's pixels
// where the projection puts them. The run's end is posed at the last goal (where every
// repository scenario ends, tests/scenarios checks that), the route walked as start -> goals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "sim/render/figure_recorder.hpp"
#include "sim/render/png_io.hpp"
#include "sim/run/nav_overlay.hpp"
#include "sim/run/scenario_extent.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/world/world.hpp"
#include "tests/render/test_scene.hpp"

namespace bipednav::sim::render {
namespace {

namespace fs = std::filesystem;

// Pixel of world point p in the panel, through MuJoCo's own camera of that view.
Eigen::Vector2d ProjectWithMujoco(const mjModel& m, const mjData& d, const CameraView& view, int w, int h,
                                  double fovy_deg, const Eigen::Vector3d& p) {
  mjModel* copy = mj_copyModel(nullptr, &m);
  copy->vis.global.fovy = static_cast<float>(fovy_deg);
  mjData* scratch = mj_makeData(copy);
  mj_copyData(scratch, copy, &d);
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(copy, &scn, 2000);
  mjvOption opt;
  mjv_defaultOption(&opt);
  mjvCamera cam = view.ToMjvCamera();
  mjv_updateScene(copy, scratch, &opt, nullptr, &cam, mjCAT_ALL, &scn);
  // The two eyes sit ipd/2 either side; a mono render uses their average.
  const mjvGLCamera gl = mjv_averageCamera(scn.camera, scn.camera + 1);
  const Eigen::Vector3d pos(gl.pos[0], gl.pos[1], gl.pos[2]);
  const Eigen::Vector3d fwd(gl.forward[0], gl.forward[1], gl.forward[2]);
  const Eigen::Vector3d up(gl.up[0], gl.up[1], gl.up[2]);
  const Eigen::Vector3d right = fwd.cross(up);
  const Eigen::Vector3d rel = p - pos;
  const double z = rel.dot(fwd);
  // glFrustum(center -/+ halfwidth, bottom, top, near): halfwidth = aspect (top - bottom) / 2.
  const double half_h = 0.5 * (gl.frustum_top - gl.frustum_bottom);
  const double half_w = half_h * static_cast<double>(w) / h;
  const double x_ndc = (gl.frustum_near * rel.dot(right) / z - gl.frustum_center) / half_w;
  const double y_ndc = (gl.frustum_near * rel.dot(up) / z - 0.5 * (gl.frustum_top + gl.frustum_bottom)) / half_h;
  mjv_freeScene(&scn);
  mj_deleteData(scratch);
  mj_deleteModel(copy);
  return Eigen::Vector2d(0.5 * (x_ndc + 1.0) * w, 0.5 * (1.0 - y_ndc) * h);
}

// Whether a pixel near `px` (within `radius` px) has the colour family of `c` (its dominant
// channel clearly above the other two).
bool ColourNear(const RgbImage& img, int x0, int y0, const Eigen::Vector2d& px, double radius, int channel) {
  for (int y = static_cast<int>(px.y() - radius); y <= static_cast<int>(px.y() + radius); ++y) {
    for (int x = static_cast<int>(px.x() - radius); x <= static_cast<int>(px.x() + radius); ++x) {
      if (x < 0 || y < 0 || x + x0 >= img.width || y + y0 >= img.height) continue;
      const auto rgb = img.At(x0 + x, y0 + y);
      const int v = rgb[static_cast<std::size_t>(channel)];
      if (v > 140 && v > 2 * rgb[(channel + 1) % 3] && v > 2 * rgb[(channel + 2) % 3]) return true;
    }
  }
  return false;
}

TEST(FigureFraming, EveryRepositoryScenarioShowsStartGoalsAndTheEndInEveryPanel) {
  int scenarios = 0;
  for (const fs::directory_entry& e : fs::directory_iterator("scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    auto scenario = LoadScenario(e.path().string());
    ASSERT_TRUE(scenario.ok()) << scenario.error();
    auto world = World::Create(*scenario, "models/digit.xml");
    ASSERT_TRUE(world.ok()) << world.error();
    const Scenario& s = *scenario;
    const std::string png = ::testing::TempDir() + "/framing_" + s.name + "_" + std::to_string(getpid()) + ".png";
    FigureRecorderConfig config;
    config.path = png;
    config.times_s = {0.0, 0.0 + 1e-3};  // two panels: the start, and the end (Finish)
    config.bounds = ScenarioExtent(s);
    config.legend = NavOverlayLegend(s);
    config.panel.area_px = 320 * 320;
    config.panel.min_side_px = 160;
    config.panel.max_side_px = 640;
    config.strip.columns = 1;
    auto fig = FigureRecorder::Create(*(*world)->model(), config);
    ASSERT_TRUE(fig.ok()) << fig.error();
    (*world)->SetObstacleTime(0.0);
    (*world)->Forward();
    std::vector<Eigen::Vector2d> goals_xy;
    for (const Goal& g : s.goals) goals_xy.emplace_back(g.pose.x, g.pose.y);
    OverlayScene overlay;
    for (std::size_t k = 0; k < goals_xy.size(); ++k) {
      Circle c;
      c.center = goals_xy[k];
      c.radius = s.success.xy_tolerance;
      c.color = k + 1 == goals_xy.size() ? kColorGoalRed : kColorGoalBlue;
      overlay.circles.push_back(c);
    }
    ASSERT_TRUE((*fig)->Capture(*(*world)->data(), overlay).ok());
    const Pose2D end = s.goals.back().pose;
    (*world)->SetObstacleTime(s.duration);
    (*world)->SetRobotPose(Eigen::Translation3d(end.x, end.y, 1.0) * Eigen::AngleAxisd(end.yaw, Eigen::Vector3d::UnitZ()), {});
    (*world)->Forward();
    std::vector<Eigen::Vector2d> route = {Eigen::Vector2d(s.robot.start.x, s.robot.start.y)};
    route.insert(route.end(), goals_xy.begin(), goals_xy.end());
    ASSERT_TRUE((*fig)->Finish(*(*world)->data(), overlay, route).ok());
    EXPECT_EQ((*fig)->panels(), 2);

    const int w = (*fig)->panel_width(), h = (*fig)->panel_height();
    const CameraView& view = (*fig)->view();
    const double fovy = (*fig)->renderer().fovy_deg();
    const int base = mj_name2id((*world)->model(), mjOBJ_BODY, "base");
    const mjtNum* final_base = (*world)->data()->xpos + 3 * base;
    std::vector<std::pair<std::string, Eigen::Vector3d>> points = {
        {"start", Eigen::Vector3d(s.robot.start.x, s.robot.start.y, 0.0)},
        {"final pose", Eigen::Vector3d(final_base[0], final_base[1], 0.0)}};
    for (std::size_t k = 0; k < goals_xy.size(); ++k) {
      points.push_back({"goal " + std::to_string(k), Eigen::Vector3d(goals_xy[k].x(), goals_xy[k].y(), 0.0)});
    }
    auto image = ReadPng(png);
    ASSERT_TRUE(image.ok()) << image.error();
    const int gap = config.strip.gap_px;
    for (const auto& [name, p] : points) {
      const Eigen::Vector2d mj = ProjectWithMujoco(*(*world)->model(), *(*world)->data(), view, w, h, fovy, p);
      auto pin = testing::Project(p, view.lookat, view.distance, view.azimuth_deg, view.elevation_deg, fovy, w, h);
      ASSERT_TRUE(pin.has_value()) << name;
      EXPECT_LT((mj - *pin).norm(), 1.0) << name << ": the two projections disagree: " << mj.transpose() << " vs " << pin->transpose() << " in " << w << "x" << h;
      EXPECT_GT(mj.x(), 0.0) << name;
      EXPECT_LT(mj.x(), w) << name;
      EXPECT_GT(mj.y(), (*fig)->top_band_px()) << name << " is under the label band";
      EXPECT_LT(mj.y(), h - (*fig)->bottom_band_px()) << name << " is under the scale bar band";
    }
    // The goal rings are in the pixels where the projection says, in both panels (stacked).
    const double px_per_m = h / (2.0 * view.distance * std::tan(0.5 * fovy * M_PI / 180.0));
    for (int panel = 0; panel < 2; ++panel) {
      const int y0 = gap + panel * (h + gap);
      for (std::size_t k = 0; k < goals_xy.size(); ++k) {
        const Eigen::Vector3d g(goals_xy[k].x(), goals_xy[k].y(), 0.0);
        const Eigen::Vector2d px = ProjectWithMujoco(*(*world)->model(), *(*world)->data(), view, w, h, fovy, g);
        // Four points of the ring; the robot standing on the last goal may hide some of them.
        int found = 0;
        for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)}) {
          const Eigen::Vector2d on_ring = px + s.success.xy_tolerance * px_per_m * dir;
          found += ColourNear(*image, gap, y0, on_ring, 2.5, k + 1 == goals_xy.size() ? 0 : 2);
        }
        EXPECT_GE(found, 2) << "goal " << k << " ring not found in panel " << panel;
      }
    }
    std::filesystem::remove(png);
    ++scenarios;
  }
  EXPECT_GE(scenarios, 10);
}

}  // namespace
}  // namespace bipednav::sim::render
