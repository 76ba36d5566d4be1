#include "nav/planning/dstar/path_smoother.hpp"

#include <algorithm>
#include <cmath>

#include "nav/planning/dstar/supercover_line.hpp"

namespace bipednav::planning {

Result<void> Validate(const PathSmootherConfig& config) {
  if (config.lethal_threshold == 0) return MakeError("PathSmootherConfig.lethal_threshold must be >= 1");
  if (!(config.max_waypoint_spacing >= 0.0) || !std::isfinite(config.max_waypoint_spacing)) {
    return MakeError("PathSmootherConfig.max_waypoint_spacing must be finite and >= 0");
  }
  return {};
}

Result<PathSmoother> PathSmoother::Create(const PathSmootherConfig& config) {
  if (auto valid = Validate(config); !valid) return MakeError(valid.error());
  return PathSmoother(config);
}

bool PathSmoother::Blocked(const CostGrid& map, Cell c) const {
  if (!map.geometry.Contains(c)) return true;
  const std::uint8_t v = map.At(c);
  if (v == cost::kNoInformation) return !config_.unknown_is_free;
  return v >= config_.lethal_threshold;
}

bool PathSmoother::SegmentClear(const CostGrid& map, Cell a, Cell b) const {
  return ForEachSupercoverCell(a, b, [&](Cell c) { return !Blocked(map, c); });
}

std::vector<Eigen::Vector2d> PathSmoother::Smooth(const CostGrid& map, const std::vector<Cell>& cells) const {
  std::vector<Eigen::Vector2d> out;
  if (cells.empty()) return out;
  const GridGeometry& g = map.geometry;
  auto centre = [&](Cell c) { return Eigen::Vector2d(g.CellCenterX(c.i), g.CellCenterY(c.j)); };

  std::vector<Cell> kept{cells.front()};
  std::size_t anchor = 0;
  while (anchor + 1 < cells.size()) {
    std::size_t next = anchor + 1;  // always allowed: the planner's own step
    while (next + 1 < cells.size() && SegmentClear(map, cells[anchor], cells[next + 1])) ++next;
    kept.push_back(cells[next]);
    anchor = next;
  }

  const double spacing = config_.max_waypoint_spacing;
  out.push_back(centre(kept.front()));
  for (std::size_t k = 1; k < kept.size(); ++k) {
    const Eigen::Vector2d a = centre(kept[k - 1]);
    const Eigen::Vector2d b = centre(kept[k]);
    const int pieces = spacing > 0.0 ? std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing - 1e-9))) : 1;
    for (int p = 1; p < pieces; ++p) out.push_back(a + (b - a) * (static_cast<double>(p) / pieces));
    out.push_back(b);
  }
  return out;
}

}  // namespace bipednav::planning
