#include "sim/render/overlay_scene.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "nav/common/segment_distance.hpp"

namespace bipednav::sim::render {
namespace {

// Appends geoms to the scene while there is room.
class GeomSink {
 public:
  GeomSink(mjvScene* scn, const OverlayStyle& style, int max_geoms)
      : scn_(scn),
        style_(style),
        limit_(scn->ngeom + std::min(std::max(0, max_geoms), scn->maxgeom - scn->ngeom)) {}

  // Returns a fresh decor geom (type, size, pos, colour, overlay material), or nullptr when the
  // scene is full. size/pos may be null (connectors set them afterwards).
  mjvGeom* Next(int type, const mjtNum* size, const mjtNum* pos, const Rgba& color) {
    if (scn_->ngeom >= limit_) {
      ++stats_.geoms_dropped;
      return nullptr;
    }
    mjvGeom* g = &scn_->geoms[scn_->ngeom++];
    mjv_initGeom(g, type, size, pos, nullptr, color.data());
    g->category = mjCAT_DECOR;
    g->emission = style_.emission;
    g->specular = 0.0F;
    g->shininess = 0.0F;
    g->reflectance = 0.0F;
    ++stats_.geoms_added;
    return g;
  }

  void Box(const Eigen::Vector3d& center, const Eigen::Vector3d& half, const Rgba& color) {
    const mjtNum size[3] = {half.x(), half.y(), half.z()};
    const mjtNum pos[3] = {center.x(), center.y(), center.z()};
    Next(mjGEOM_BOX, size, pos, color);
  }

  void Segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int type,
               const Rgba& color) {
    if ((b - a).norm() < 1e-9) return;
    if (mjvGeom* g = Next(type, nullptr, nullptr, color)) {
      mjv_makeConnector(g, type, radius, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
    }
  }

  void Disc(const Eigen::Vector3d& center, double radius, double half_height, const Rgba& color) {
    const mjtNum size[3] = {radius, radius, half_height};
    const mjtNum pos[3] = {center.x(), center.y(), center.z()};
    Next(mjGEOM_CYLINDER, size, pos, color);
  }

  const OverlayStats& stats() const { return stats_; }

 private:
  mjvScene* scn_;
  OverlayStyle style_;
  int limit_;  // geom count not to exceed
  OverlayStats stats_;
};

int RingSegments(const OverlayStyle& style) { return std::max(3, style.ring_segments); }

}  // namespace

std::vector<CellRun> MergeCellRuns(const CellLayer& layer) {
  std::vector<CellRun> runs;
  if (layer.centers.empty() || !(layer.cell_size > 0.0)) return runs;
  const Eigen::Vector2d origin = layer.centers.front();
  std::vector<std::pair<long, long>> cells;  // (row j, column i)
  cells.reserve(layer.centers.size());
  for (const Eigen::Vector2d& c : layer.centers) {
    const Eigen::Vector2d rel = (c - origin) / layer.cell_size;
    cells.emplace_back(std::lround(rel.y()), std::lround(rel.x()));
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  for (std::size_t k = 0; k < cells.size();) {
    std::size_t end = k + 1;
    while (end < cells.size() && cells[end].first == cells[k].first &&
           cells[end].second == cells[end - 1].second + 1) {
      ++end;
    }
    CellRun run;
    run.first_center =
        origin + layer.cell_size * Eigen::Vector2d(static_cast<double>(cells[k].second),
                                                   static_cast<double>(cells[k].first));
    run.length = static_cast<int>(end - k);
    runs.push_back(run);
    k = end;
  }
  return runs;
}

std::vector<Eigen::Vector2d> SimplifyPolyline(const std::vector<Eigen::Vector2d>& points,
                                              double tolerance_m) {
  if (points.size() <= 2 || !(tolerance_m > 0.0)) return points;
  std::vector<Eigen::Vector2d> kept = {points.front()};
  std::size_t anchor = 0;  // index of the last kept point
  for (std::size_t next = 2; next < points.size(); ++next) {
    // Can the segment anchor -> next replace every point strictly between them?
    bool fits = true;
    for (std::size_t k = anchor + 1; k < next && fits; ++k) {
      fits = PointSegmentDistance(points[k], points[anchor], points[next]) <= tolerance_m;
    }
    if (!fits) {
      anchor = next - 1;
      kept.push_back(points[anchor]);
    }
  }
  kept.push_back(points.back());
  return kept;
}

int CountOverlayGeoms(const OverlayScene& overlay, const OverlayStyle& style) {
  int n = static_cast<int>(overlay.arrows.size());
  for (const Circle& c : overlay.circles) n += c.filled ? 1 : RingSegments(style);
  for (const Polyline& p : overlay.polylines) {
    const auto pts = SimplifyPolyline(p.points, style.polyline_tolerance_m);
    for (std::size_t k = 1; k < pts.size(); ++k) n += (pts[k] - pts[k - 1]).norm() >= 1e-9;
  }
  for (const CellLayer& layer : overlay.cells) n += static_cast<int>(MergeCellRuns(layer).size());
  return n;
}

OverlayStats AppendOverlay(const OverlayScene& overlay, const OverlayStyle& style, mjvScene* scn,
                           int max_geoms) {
  GeomSink sink(scn, style, max_geoms);
  for (const Arrow& a : overlay.arrows) {
    const Eigen::Vector3d from(a.origin.x(), a.origin.y(), a.z);
    const Eigen::Vector3d to =
        from + a.length * Eigen::Vector3d(std::cos(a.yaw), std::sin(a.yaw), 0.0);
    sink.Segment(from, to, 0.5 * a.width, mjGEOM_ARROW, a.color);
  }
  for (const Circle& c : overlay.circles) {
    const Eigen::Vector3d center(c.center.x(), c.center.y(), c.z);
    if (c.filled) {
      sink.Disc(center, c.radius, 0.005, c.color);
      continue;
    }
    const int n = RingSegments(style);
    for (int k = 0; k < n; ++k) {
      const double t0 = 2.0 * M_PI * k / n;
      const double t1 = 2.0 * M_PI * (k + 1) / n;
      sink.Segment(center + c.radius * Eigen::Vector3d(std::cos(t0), std::sin(t0), 0.0),
                   center + c.radius * Eigen::Vector3d(std::cos(t1), std::sin(t1), 0.0),
                   0.5 * c.line_width, mjGEOM_CAPSULE, c.color);
    }
  }
  for (const Polyline& p : overlay.polylines) {
    const std::vector<Eigen::Vector2d> pts = SimplifyPolyline(p.points, style.polyline_tolerance_m);
    for (std::size_t k = 1; k < pts.size(); ++k) {
      sink.Segment(Eigen::Vector3d(pts[k - 1].x(), pts[k - 1].y(), p.z),
                   Eigen::Vector3d(pts[k].x(), pts[k].y(), p.z), 0.5 * p.width, mjGEOM_CAPSULE,
                   p.color);
    }
  }
  for (const CellLayer& layer : overlay.cells) {
    const double s = layer.cell_size;
    for (const CellRun& run : MergeCellRuns(layer)) {
      const double half_len = 0.5 * s * run.length;
      const Eigen::Vector3d center(run.first_center.x() - 0.5 * s + half_len, run.first_center.y(),
                                   layer.z);
      sink.Box(center, Eigen::Vector3d(half_len, 0.5 * s, 0.5 * layer.thickness), layer.color);
    }
  }
  return sink.stats();
}

}  // namespace bipednav::sim::render
