#include "nav/planning/dstar/dstar_lite.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "nav/planning/dstar/cell_snap.hpp"

namespace bipednav::planning {

Result<void> Validate(const DStarLiteConfig& config) {
  if (!(config.max_snap_distance >= 0.0) || !std::isfinite(config.max_snap_distance)) {
    return MakeError("DStarLiteConfig.max_snap_distance must be finite and >= 0");
  }
  return {};
}

Result<DStarLite> DStarLite::Create(const DStarLiteConfig& config) {
  if (auto valid = Validate(config); !valid) return MakeError(valid.error());
  auto model = TraversalCostModel::Create(config.cost);
  if (!model) return MakeError("DStarLiteConfig.cost: " + model.error());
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

void DStarLite::SetGoal(double x, double y) {
  // A goal in another cell restarts the search at ComputePlan (goal cell != s_goal_); the same
  // cell again (e.g. the executive re-sending its goal) keeps the search.
  goal_xy_ = std::make_pair(x, y);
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
