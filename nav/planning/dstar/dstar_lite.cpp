#include "nav/planning/dstar/dstar_lite.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "nav/planning/dstar/cell_snap.hpp"
#include "nav/planning/dstar/grid_alignment.hpp"

namespace bipednav::planning {
namespace {

bool SameGeometry(const GridGeometry& a, const GridGeometry& b) {
  return a.resolution == b.resolution && a.origin_x == b.origin_x && a.origin_y == b.origin_y &&
         a.width == b.width && a.height == b.height;
}

}  // namespace

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kStartBlocked: return "start_blocked";
    case PlanStatus::kGoalBlocked: return "goal_blocked";
    case PlanStatus::kNoGoal: return "no_goal";
    case PlanStatus::kNoStart: return "no_start";
    case PlanStatus::kNoMap: return "no_map";
    case PlanStatus::kStartOutsideMap: return "start_outside_map";
    case PlanStatus::kGoalOutsideMap: return "goal_outside_map";
  }
  return "unknown";
}

Result<DStarLite> DStarLite::Create(const DStarLiteConfig& config) {
  auto model = TraversalCostModel::Create(config.cost);
  if (!model) return MakeError("DStarLiteConfig.cost: " + model.error());
  if (!(config.max_snap_distance >= 0.0) || !std::isfinite(config.max_snap_distance)) {
    return MakeError("DStarLiteConfig.max_snap_distance must be finite and >= 0");
  }
  return DStarLite(config, *model);
}

DStarLite::DStarLite(const DStarLiteConfig& config, const TraversalCostModel& model)
    : config_(config), model_(model) {}

void DStarLite::SetMap(const CostGrid& map) {
  map_ = map;
  have_map_ = true;
  RebuildPaddedFactors();
  pending_restart_ = true;
  path_dirty_ = true;
}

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

void DStarLite::SetGoal(double x, double y) {
  goal_xy_ = std::make_pair(x, y);
  pending_restart_ = true;
  path_dirty_ = true;
}

void DStarLite::SetStart(double x, double y) { start_xy_ = std::make_pair(x, y); }

DStarKey DStarLite::CalculateKey(std::uint32_t v, Cell c) const {
  const double m = std::min(g_[v], rhs_[v]);
  return DStarKey{m + H(c, s_start_) + k_m_, m};
}

void DStarLite::UpdateVertex(std::uint32_t v, Cell c) {
  const bool queued = queue_.Contains(v);
  if (g_[v] != rhs_[v]) {
    if (queued) {
      queue_.Update(v, CalculateKey(v, c));
    } else {
      queue_.Insert(v, CalculateKey(v, c));
    }
  } else if (queued) {
    queue_.Remove(v);
  }
}

double DStarLite::MinSuccessorRhs(std::uint32_t v) const {
  double best = kInfCost;
  for (int d = 0; d < 8; ++d) {
    const double c = Edge(v, d);
    if (c != kInfCost) best = std::min(best, c + g_[v + off_[d]]);
  }
  return best;
}

void DStarLite::InitializeSearch(Cell start, Cell goal) {
  const std::size_t n = f_.size();
  g_.assign(n, kInfCost);
  rhs_.assign(n, kInfCost);
  queue_.Reset(n);
  k_m_ = 0.0;
  s_start_ = s_last_ = start;
  s_goal_ = goal;
  const std::uint32_t gv = Vertex(goal);
  rhs_[gv] = 0.0;
  queue_.Insert(gv, DStarKey{H(start, goal), 0.0});
  search_active_ = true;
  pending_restart_ = false;
  path_dirty_ = true;
}

void DStarLite::ComputeShortestPath(std::size_t* expansions) {
  const std::uint32_t s = Vertex(s_start_);
  const std::uint32_t goal = Vertex(s_goal_);
  while (!queue_.Empty() && (queue_.TopKey() < CalculateKey(s, s_start_) || rhs_[s] > g_[s])) {
    const std::uint32_t v = queue_.Top();
    const Cell u = CellOfVertex(v);
    const DStarKey k_old = queue_.TopKey();
    const DStarKey k_new = CalculateKey(v, u);
    if (k_old < k_new) {
      queue_.Update(v, k_new);
      continue;
    }
    ++*expansions;
    if (g_[v] > rhs_[v]) {  // over-consistent: settle g
      g_[v] = rhs_[v];
      queue_.Remove(v);
      for (int d = 0; d < 8; ++d) {
        const double c = Edge(v, d);  // = c(s', u) by symmetry
        if (c == kInfCost) continue;
        const std::uint32_t p = v + off_[d];
        if (p != goal && c + g_[v] < rhs_[p]) {
          rhs_[p] = c + g_[v];
          UpdateVertex(p, Cell{u.i + kNeighbourDi[d], u.j + kNeighbourDj[d]});
        }
      }
    } else {  // under-consistent: raise g to infinity and repair the dependants
      const double g_old = g_[v];
      g_[v] = kInfCost;
      for (int d = 0; d < 8; ++d) {
        const double c = Edge(v, d);
        if (c == kInfCost) continue;
        const std::uint32_t p = v + off_[d];
        if (p != goal && rhs_[p] == c + g_old) {
          rhs_[p] = MinSuccessorRhs(p);
          UpdateVertex(p, Cell{u.i + kNeighbourDi[d], u.j + kNeighbourDj[d]});
        }
      }
      if (v != goal) rhs_[v] = MinSuccessorRhs(v);
      UpdateVertex(v, u);
    }
  }
}

bool DStarLite::ExtractPath(PlanResult* out) const {
  const GridGeometry& geo = map_.geometry;
  out->cells.clear();
  out->waypoints.clear();
  out->cost = 0.0;
  out->length = 0.0;
  std::uint32_t v = Vertex(s_start_);
  const std::uint32_t goal = Vertex(s_goal_);
  out->cells.push_back(s_start_);
  const std::size_t max_steps = geo.size();
  while (v != goal) {
    if (out->cells.size() > max_steps) return false;
    int best_d = -1;
    double best = kInfCost, best_c = kInfCost;
    for (int d = 0; d < 8; ++d) {
      const double c = Edge(v, d);
      if (c == kInfCost) continue;
      const double total = c + g_[v + off_[d]];
      if (total < best) {
        best = total;
        best_c = c;
        best_d = d;
      }
    }
    if (best_d < 0) return false;
    v += off_[best_d];
    out->cost += best_c;
    out->length += 2.0 * half_step_[best_d];
    out->cells.push_back(CellOfVertex(v));
  }
  out->waypoints.reserve(out->cells.size());
  for (const Cell& c : out->cells) out->waypoints.emplace_back(geo.CellCenterX(c.i), geo.CellCenterY(c.j));
  return true;
}

std::optional<Cell> DStarLite::ResolveCell(double x, double y, bool* snapped, PlanStatus outside,
                                           PlanStatus blocked, PlanStatus* status) const {
  const GridGeometry& geo = map_.geometry;
  const double fx = std::floor((x - geo.origin_x) / geo.resolution);
  const double fy = std::floor((y - geo.origin_y) / geo.resolution);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < geo.width && fy < geo.height)) {
    *status = outside;
    return std::nullopt;
  }
  const Cell c{static_cast<int>(fx), static_cast<int>(fy)};
  const std::optional<Cell> free = NearestTraversableCell(map_, model_, c, config_.max_snap_distance);
  if (!free) {
    *status = blocked;
    return std::nullopt;
  }
  *snapped = *free != c;
  return free;
}

PlanResult DStarLite::ComputePlan() {
  PlanResult r;
  r.stats.vertex_updates = pending_vertex_updates_;
  r.stats.geometry_changed = pending_geometry_change_;
  pending_vertex_updates_ = 0;
  pending_geometry_change_ = false;
  auto finish = [&](PlanStatus status) {
    r.status = status;
    r.stats.total_expansions = total_expansions_;
    r.stats.queue_size = queue_.Size();
    return r;
  };
  if (!have_map_) return finish(PlanStatus::kNoMap);
  if (!goal_xy_) return finish(PlanStatus::kNoGoal);
  if (!start_xy_) return finish(PlanStatus::kNoStart);
  PlanStatus status = PlanStatus::kOk;
  const auto goal = ResolveCell(goal_xy_->first, goal_xy_->second, &r.goal_snapped,
                                PlanStatus::kGoalOutsideMap, PlanStatus::kGoalBlocked, &status);
  if (!goal) return finish(status);
  const auto start = ResolveCell(start_xy_->first, start_xy_->second, &r.start_snapped,
                                 PlanStatus::kStartOutsideMap, PlanStatus::kStartBlocked, &status);
  if (!start) return finish(status);
  r.start_cell = *start;
  r.goal_cell = *goal;

  if (!search_active_ || pending_restart_ || *goal != s_goal_) {
    InitializeSearch(*start, *goal);
    r.stats.search_restarted = true;
  } else if (*start != s_start_) {
    // The robot moved: all queued keys stay lower bounds if k_m grows by h(s_last, s_start).
    k_m_ += H(s_last_, *start);
    s_start_ = s_last_ = *start;
    path_dirty_ = true;
  }
  ComputeShortestPath(&r.stats.expansions);
  total_expansions_ += r.stats.expansions;
  if (r.stats.expansions > 0) path_dirty_ = true;

  if (!path_dirty_) {  // nothing changed: reuse the previous path
    last_.stats = r.stats;
    last_.start_snapped = r.start_snapped;
    last_.goal_snapped = r.goal_snapped;
    r = last_;
    return finish(r.status);
  }
  const bool reachable = rhs_[Vertex(s_start_)] != kInfCost;
  r.status = reachable && ExtractPath(&r) ? PlanStatus::kOk : PlanStatus::kNoPath;
  if (r.status != PlanStatus::kOk) {
    r.cells.clear();
    r.waypoints.clear();
    r.cost = kInfCost;
    r.length = 0.0;
  }
  path_dirty_ = false;
  last_ = r;
  return finish(r.status);
}

}  // namespace bipednav::planning
