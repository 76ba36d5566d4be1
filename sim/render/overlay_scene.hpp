// OverlayScene: navigation drawings added to the rendered MuJoCo scene as extra decor geoms
// (mjvGeom appended to mjvScene after mjv_updateScene). Plain Eigen/arrays only, no nav types:
// the caller converts its maps and paths into these lists.
//
// Frame: world (x forward, y left, z up), metres, radians. Everything is drawn as flat shapes at a
// given height `z` above the floor; give stacked layers different z (a few mm apart) so coplanar
// faces do not z-fight. Colours are linear RGBA in [0, 1]; alpha < 1 is drawn transparent.
//
// Paper figure conventions (kColor* below): global-map obstacles black; local-map obstacles purple,
// inflated cells blue; global path red; TEB trajectory green; travelled path purple; goals red and
// blue circles; the odometry estimate a red arrow (drawn beside the true pose).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

namespace bipednav::sim::render {

using Rgba = std::array<float, 4>;

inline constexpr Rgba kColorGlobalMap{0.0F, 0.0F, 0.0F, 1.0F};
inline constexpr Rgba kColorLocalObstacle{0.55F, 0.0F, 0.65F, 1.0F};
inline constexpr Rgba kColorInflated{0.1F, 0.3F, 1.0F, 0.5F};
inline constexpr Rgba kColorGlobalPath{1.0F, 0.0F, 0.0F, 1.0F};
inline constexpr Rgba kColorTebTrajectory{0.0F, 0.8F, 0.0F, 1.0F};
inline constexpr Rgba kColorTravelled{0.6F, 0.2F, 0.8F, 1.0F};
inline constexpr Rgba kColorGoalRed{1.0F, 0.1F, 0.1F, 1.0F};
inline constexpr Rgba kColorGoalBlue{0.1F, 0.2F, 1.0F, 1.0F};
inline constexpr Rgba kColorOdometry{1.0F, 0.0F, 0.0F, 1.0F};

/// Occupied grid cells, each drawn as a flat square box of side `cell_size` centred on its
/// centre. Cells of one layer lying on a common grid are merged into row runs (one geom per run).
struct CellLayer {
  std::vector<Eigen::Vector2d> centers;  // m, world xy of each cell centre
  double cell_size = 0.1;                // m, > 0 (global map 0.1, local map 0.05)
  double z = 0.005;                      // m, height of the slab's centre
  double thickness = 0.01;               // m
  Rgba color = kColorGlobalMap;
};

/// A path drawn as capsules of radius `width / 2` between consecutive points.
struct Polyline {
  std::vector<Eigen::Vector2d> points;  // m, world xy
  double width = 0.04;                  // m
  double z = 0.02;                      // m
  Rgba color = kColorGlobalPath;
};

/// A goal marker: a filled disc (thin cylinder) or, if !filled, a ring of `line_width`.
struct Circle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // m, world xy
  double radius = 0.2;                               // m
  double z = 0.01;                                   // m
  bool filled = false;
  double line_width = 0.04;  // m (ring only)
  Rgba color = kColorGoalRed;
};

/// A planar pose arrow from `origin` along `yaw`.
struct Arrow {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // m, world xy
  double yaw = 0.0;                                  // rad, world frame
  double length = 0.5;                               // m
  double width = 0.05;                               // m, shaft diameter
  double z = 0.05;                                   // m
  Rgba color = kColorOdometry;
};

struct OverlayScene {
  std::vector<CellLayer> cells;
  std::vector<Polyline> polylines;
  std::vector<Circle> circles;
  std::vector<Arrow> arrows;

  bool empty() const {
    return cells.empty() && polylines.empty() && circles.empty() && arrows.empty();
  }
};

/// Look of overlay geoms. MuJoCo lights every geom; emission adds a light-independent share of
/// the colour so overlays stay readable in dim chase views. Keep it low: emission plus the scene
/// lights saturate bright colours towards white (0.2 keeps the paper's hues in a lit top-down
/// view). Specular/shininess/reflectance are 0 so overlays read as flat paint.
struct OverlayStyle {
  float emission = 0.2F;
  int ring_segments = 24;  // capsules per ring (Circle with filled == false), >= 3
  // Polyline points closer than this (m) to the straight line through their kept neighbours are
  // dropped before drawing: grid paths (D* waypoints) are mostly collinear, and every geom costs
  // render time under software GL. 0 keeps every point.
  double polyline_tolerance_m = 0.005;
};

struct OverlayStats {
  int geoms_added = 0;
  int geoms_dropped = 0;  // shapes not drawn because scn->maxgeom was reached
};

/// Appends the overlay to scn->geoms[scn->ngeom…], adding at most `max_geoms` geoms and never
/// exceeding scn->maxgeom. Order: arrows, circles, polylines, then cell layers (in list order), so
/// the small markers survive a full scene. Call after mjv_updateScene() and before mjr_render().
OverlayStats AppendOverlay(const OverlayScene& overlay, const OverlayStyle& style, mjvScene* scn,
                           int max_geoms = std::numeric_limits<int>::max());

/// Number of geoms AppendOverlay() would need (for sizing mjvScene).
int CountOverlayGeoms(const OverlayScene& overlay, const OverlayStyle& style);

/// Row runs of a cell layer after snapping to its grid: (first centre, number of cells), runs
/// along +x. Exposed for tests.
struct CellRun {
  Eigen::Vector2d first_center;
  int length = 1;
};
std::vector<CellRun> MergeCellRuns(const CellLayer& layer);

/// The points of `points` kept for drawing with the given tolerance (m): the first and last are
/// always kept; an interior point is dropped when every point since the last kept one lies within
/// `tolerance_m` of the segment from that kept point to the next candidate. Exposed for tests.
std::vector<Eigen::Vector2d> SimplifyPolyline(const std::vector<Eigen::Vector2d>& points,
                                              double tolerance_m);

}  // namespace bipednav::sim::render
