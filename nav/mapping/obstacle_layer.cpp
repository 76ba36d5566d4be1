#include "nav/mapping/obstacle_layer.hpp"

#include <algorithm>
#include <cmath>

#include "nav/mapping/bresenham.hpp"
#include "nav/mapping/grid_resample.hpp"

namespace bipednav::mapping {

Result<void> Validate(const ObstacleLayerConfig& config) {
  if (!(config.obstacle_max_range > 0.0)) return MakeError("ObstacleLayerConfig: obstacle_max_range must be > 0");
  if (!(config.raytrace_max_range > 0.0)) return MakeError("ObstacleLayerConfig: raytrace_max_range must be > 0");
  return {};
}

Result<std::unique_ptr<ObstacleLayer>> ObstacleLayer::Create(const ObstacleLayerConfig& config) {
  if (auto valid = Validate(config); !valid) return MakeError(valid.error());
  return std::unique_ptr<ObstacleLayer>(new ObstacleLayer(config));
}

void ObstacleLayer::AddObservation(const Observation& observation) { pending_.push_back(observation); }
void ObstacleLayer::AddObservation(Observation&& observation) { pending_.push_back(std::move(observation)); }

void ObstacleLayer::MatchGeometry(const GridGeometry& geometry) {
  if (state_.empty()) {
    state_.assign(geometry.size(), cost::kNoInformation);
  } else {
    state_ = ResampleWorldFixed(state_, geometry_, geometry, cost::kNoInformation);
  }
  geometry_ = geometry;
  stamp_.assign(geometry.size(), 0);
  epoch_ = 0;
  touched_ = CellWindow{};
}

void ObstacleLayer::Set(const Cell& c, std::uint8_t state) {
  std::uint8_t& s = state_[geometry_.Index(c)];
  if (s == state) return;
  s = state;
  Touch(c, c);
}

void ObstacleLayer::Touch(Cell a, Cell b) {
  // The in-grid part of a ray lies in the bounding box of its end cells, clamped to the grid.
  auto clamp = [&](Cell* c) {
    c->i = std::clamp(c->i, 0, geometry_.width - 1);
    c->j = std::clamp(c->j, 0, geometry_.height - 1);
  };
  clamp(&a);
  clamp(&b);
  const CellWindow w{std::min(a.i, b.i), std::min(a.j, b.j), std::max(a.i, b.i), std::max(a.j, b.j)};
  if (touched_.empty()) {
    touched_ = w;
    return;
  }
  touched_.min_i = std::min(touched_.min_i, w.min_i);
  touched_.min_j = std::min(touched_.min_j, w.min_j);
  touched_.max_i = std::max(touched_.max_i, w.max_i);
  touched_.max_j = std::max(touched_.max_j, w.max_j);
}

void ObstacleLayer::Process(const Observation& obs) {
  const GridGeometry& g = geometry_;
  const double ox = obs.origin.x();
  const double oy = obs.origin.y();
  const Cell origin = g.WorldToCellUnchecked(ox, oy);
  const bool origin_inside = g.Contains(origin);
  const double max_ray = config_.raytrace_max_range;
  const double max_ray2 = max_ray * max_ray;
  const std::size_t w = static_cast<std::size_t>(g.width);
  if (epoch_ >= 0x7FFFFFF0u) {  // tags would wrap: reset (practically never)
    std::fill(stamp_.begin(), stamp_.end(), 0);
    epoch_ = 0;
  }
  ++epoch_;
  const std::uint32_t tag_exclusive = 2 * epoch_;     // a ray excluding its end cell is traced
  const std::uint32_t tag_inclusive = 2 * epoch_ + 1;  // a ray including its end cell is traced
  auto clear_ray = [&](const Eigen::Vector3f& p, bool include_end) {
    double ex = p.x();
    double ey = p.y();
    const double dx = ex - ox;
    const double dy = ey - oy;
    const double len2 = dx * dx + dy * dy;
    if (len2 > max_ray2) {
      const double k = max_ray / std::sqrt(len2);
      ex = ox + dx * k;
      ey = oy + dy * k;
      include_end = true;
    }
    const Cell end = g.WorldToCellUnchecked(ex, ey);
    const bool end_inside = g.Contains(end);
    if (end_inside) {
      // Rays from one origin cell to one end cell are identical: trace each once (an inclusive
      // ray covers an exclusive one).
      std::uint32_t& s = stamp_[g.Index(end)];
      if (s == tag_inclusive || (s == tag_exclusive && !include_end)) return;
      s = include_end ? tag_inclusive : tag_exclusive;
    }
    bool changed = false;
    if (origin_inside && end_inside) {  // the whole ray is inside: no per-cell bounds check
      TraceLine(origin, end, [&](const Cell& c) {
        std::uint8_t& v = state_[static_cast<std::size_t>(c.j) * w + static_cast<std::size_t>(c.i)];
        const bool clear = include_end || c != end;
        changed |= clear && v != cost::kFree;
        if (clear) v = cost::kFree;
      });
    } else {
      TraceLine(origin, end, [&](const Cell& c) {
        if ((!include_end && c == end) || !g.Contains(c)) return;
        std::uint8_t& v = state_[g.Index(c)];
        changed |= v != cost::kFree;
        v = cost::kFree;
      });
    }
    if (changed) Touch(origin, end);
  };
  for (const Eigen::Vector3f& p : obs.free_points) clear_ray(p, true);
  for (const Eigen::Vector3f& p : obs.obstacles) clear_ray(p, false);
}

void ObstacleLayer::UpdateBounds(const Pose2D& /*robot*/, WorldBounds* bounds) {
  const GridGeometry& g = geometry_;
  for (const Observation& obs : pending_) Process(obs);
  const double max_mark2 = config_.obstacle_max_range * config_.obstacle_max_range;
  for (const Observation& obs : pending_) {
    for (const Eigen::Vector3f& p : obs.obstacles) {
      const double dx = p.x() - obs.origin.x();
      const double dy = p.y() - obs.origin.y();
      if (dx * dx + dy * dy > max_mark2) continue;
      const Cell c = g.WorldToCellUnchecked(p.x(), p.y());
      if (g.Contains(c)) Set(c, cost::kLethal);
    }
  }
  pending_.clear();
  if (touched_.empty()) return;
  bounds->Expand(g.CellCenterX(touched_.min_i), g.CellCenterY(touched_.min_j));
  bounds->Expand(g.CellCenterX(touched_.max_i), g.CellCenterY(touched_.max_j));
  touched_ = CellWindow{};
}

void ObstacleLayer::UpdateCosts(CostGrid* master, const CellWindow& window) {
  const GridGeometry& g = geometry_;
  for (int j = window.min_j; j <= window.max_j; ++j) {
    const std::size_t base = g.Index(Cell{window.min_i, j});
    for (int i = window.min_i; i <= window.max_i; ++i) {
      const std::size_t k = base + static_cast<std::size_t>(i - window.min_i);
      const std::uint8_t s = state_[k];
      master->cells[k] = s == cost::kLethal ? cost::kLethal : (s == cost::kFree ? cost::kFree : config_.unknown_cost);
    }
  }
}

}  // namespace bipednav::mapping
