// DStarLite's map side: the padded factor grid, incremental cost updates (vertex updates for the
// changed cells' neighbourhoods) and re-anchoring on map growth. See dstar_lite.hpp.
#include <algorithm>
#include <utility>

#include "nav/planning/dstar/dstar_lite.hpp"
#include "nav/planning/dstar/grid_alignment.hpp"

namespace bipednav::planning {
namespace {

bool SameGeometry(const GridGeometry& a, const GridGeometry& b) {
  return a.resolution == b.resolution && a.origin_x == b.origin_x && a.origin_y == b.origin_y &&
         a.width == b.width && a.height == b.height;
}

}  // namespace

void DStarLite::RebuildPaddedFactors() {
  const GridGeometry& geo = map_.geometry;
  h_side_ = QuantizeCost(geo.resolution);
  h_diag_ = QuantizeCost(geo.resolution * kSqrt2);
  pw_ = geo.width + 2;
  const std::size_t n = static_cast<std::size_t>(pw_) * static_cast<std::size_t>(geo.height + 2);
  f_.assign(n, kInfCost);
  for (int j = 0; j < geo.height; ++j) {
    for (int i = 0; i < geo.width; ++i) f_[Vertex(Cell{i, j})] = model_.Factor(map_.At(Cell{i, j}));
  }
  for (int d = 0; d < 8; ++d) {
    off_[d] = static_cast<std::uint32_t>(kNeighbourDj[d] * pw_ + kNeighbourDi[d]);
    side_a_[d] = static_cast<std::uint32_t>(kNeighbourDi[d]);
    side_b_[d] = static_cast<std::uint32_t>(kNeighbourDj[d] * pw_);
    half_step_[d] = 0.5 * geo.resolution * (d < 4 ? 1.0 : kSqrt2);
  }
  stamp_.assign(n, 0);
  stamp_counter_ = 0;
  search_active_ = false;
}

void DStarLite::ApplyMapChange(const CostGrid& map_after, const MapChange& change) {
  if (!have_map_) {
    SetMap(map_after);
    return;
  }
  if (change.geometry_changed || !SameGeometry(map_.geometry, map_after.geometry)) {
    pending_geometry_change_ = true;
    if (!SameGeometry(map_.geometry, map_after.geometry) && !Reanchor(map_after)) SetMap(map_after);
    if (SameGeometry(map_.geometry, map_after.geometry) && map_.cells != map_after.cells) {
      // The report may be incomplete across a geometry change: compare every cell.
      std::vector<Cell> diff;
      for (std::size_t k = 0; k < map_.cells.size(); ++k) {
        if (map_.cells[k] != map_after.cells[k]) diff.push_back(map_.geometry.CellOf(k));
      }
      RepairCells(map_after, diff, {});
    }
    return;
  }
  RepairCells(map_after, change.changed_cells, {});
}

void DStarLite::RepairCells(const CostGrid& map_after, const std::vector<Cell>& changed,
                            const std::vector<Cell>& also_affected) {
  std::vector<std::uint32_t> affected;
  if (++stamp_counter_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_counter_ = 1;
  }
  const GridGeometry& geo = map_.geometry;
  auto mark_neighbourhood = [&](Cell c) {
    // Every edge whose cost reads cell c (incident edges and the diagonals that pass by c as a
    // corner) joins two vertices of c's 3x3 neighbourhood.
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const Cell q{c.i + di, c.j + dj};
        if (!geo.Contains(q)) continue;
        const std::uint32_t v = Vertex(q);
        if (stamp_[v] == stamp_counter_) continue;
        stamp_[v] = stamp_counter_;
        affected.push_back(v);
      }
    }
  };
  for (const Cell& c : changed) {
    if (!geo.Contains(c)) continue;
    const std::uint8_t now = map_after.At(c);
    if (map_.At(c) == now) continue;
    map_.At(c) = now;
    f_[Vertex(c)] = model_.Factor(now);
    path_dirty_ = true;
    if (search_active_) mark_neighbourhood(c);
  }
  if (search_active_) {
    for (const Cell& c : also_affected) mark_neighbourhood(c);
  }
  // All costs are updated first, then the rhs values that may depend on them.
  const std::uint32_t goal = search_active_ ? Vertex(s_goal_) : 0;
  for (std::uint32_t v : affected) {
    if (v != goal) rhs_[v] = MinSuccessorRhs(v);
    UpdateVertex(v, CellOfVertex(v));
  }
  pending_vertex_updates_ += affected.size();
}

bool DStarLite::Reanchor(const CostGrid& map_after) {
  const std::optional<Cell> off = EmbeddingOffset(map_.geometry, map_after.geometry);
  if (!search_active_ || pending_restart_ || !off) return false;
  const GridGeometry old_geo = map_.geometry;
  const int old_pw = pw_;
  CostGrid old_map = std::move(map_);
  std::vector<double> old_g = std::move(g_), old_rhs = std::move(rhs_);
  std::vector<std::pair<std::uint32_t, DStarKey>> old_queue;
  queue_.ForEach([&](std::uint32_t v, const DStarKey& k) { old_queue.emplace_back(v, k); });

  // The new map with the old region's costs: RepairCells below applies the differences.
  map_ = map_after;
  for (int j = 0; j < old_geo.height; ++j) {
    for (int i = 0; i < old_geo.width; ++i) map_.At(Cell{i + off->i, j + off->j}) = old_map.At(Cell{i, j});
  }
  RebuildPaddedFactors();
  search_active_ = true;
  g_.assign(f_.size(), kInfCost);
  rhs_.assign(f_.size(), kInfCost);
  auto remap = [&](std::uint32_t v_old) {
    const int i = static_cast<int>(v_old % static_cast<std::uint32_t>(old_pw)) - 1;
    const int j = static_cast<int>(v_old / static_cast<std::uint32_t>(old_pw)) - 1;
    return Vertex(Cell{i + off->i, j + off->j});
  };
  for (int j = 0; j < old_geo.height; ++j) {
    for (int i = 0; i < old_geo.width; ++i) {
      const std::uint32_t v_old = static_cast<std::uint32_t>((j + 1) * old_pw + (i + 1));
      const std::uint32_t v = remap(v_old);
      g_[v] = old_g[v_old];
      rhs_[v] = old_rhs[v_old];
    }
  }
  // Keys stay valid: h is translation invariant and start and goal shift with the cells.
  queue_.Reset(f_.size());
  for (const auto& [v_old, key] : old_queue) queue_.Insert(remap(v_old), key);
  auto shift = [&](Cell c) { return Cell{c.i + off->i, c.j + off->j}; };
  s_start_ = shift(s_start_);
  s_last_ = shift(s_last_);
  s_goal_ = shift(s_goal_);

  // Changed: old cells whose cost differs. Affected as well: the old border ring and, through its
  // 3x3 neighbourhoods, the new cells next to it (the only new cells whose rhs can be finite; all
  // other new cells have g = rhs = inf, consistent).
  std::vector<Cell> changed, ring;
  for (int j = 0; j < map_after.geometry.height; ++j) {
    for (int i = 0; i < map_after.geometry.width; ++i) {
      const Cell c{i, j};
      const bool inside = i >= off->i && j >= off->j && i < off->i + old_geo.width && j < off->j + old_geo.height;
      if (inside) {
        const bool border = i == off->i || j == off->j || i == off->i + old_geo.width - 1 || j == off->j + old_geo.height - 1;
        if (map_.At(c) != map_after.At(c)) changed.push_back(c);
        if (border) ring.push_back(c);
      }
    }
  }
  RepairCells(map_after, changed, ring);
  path_dirty_ = true;
  return true;
}

}  // namespace bipednav::planning
