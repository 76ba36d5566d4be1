// D* Lite global planner (Koenig & Likhachev 2002, the optimized version) on an 8-connected
// CostGrid, as in the paper's global planner (docs/architecture.md).
//
// The search runs from the goal to the start. Keys (paper, Fig. "D* Lite optimized"):
//   k(s) = [min(g(s), rhs(s)) + h(s, s_start) + k_m ; min(g(s), rhs(s))]
// with h the octile heuristic and k_m += h(s_last, s_start) whenever the start cell changes.
// Edge costs follow traversal_cost.hpp. A map change triggers vertex updates only for the changed
// cells and their 8 neighbours (every edge whose cost can depend on a changed cell joins two of
// those vertices), never a rebuild. A new goal or SetMap restarts the search. When the map grows
// (MapChange::geometry_changed) and the old grid embeds in the new one cell for cell
// (grid_alignment.hpp), the search state is re-anchored: g, rhs and the queue move to the new
// indices, and only the old border ring and any cells whose cost differs get vertex updates.
// Otherwise (resolution change, rolling window that dropped cells) the search restarts.
// Reported in PlanStats::geometry_changed and search_restarted.
//
// Start and goal: world positions resolved to cells at each ComputePlan; a start or goal in an
// untraversable cell is snapped to the nearest traversable cell within max_snap_distance
// (cell_snap.hpp) and reported, or the call returns kStartBlocked / kGoalBlocked.
// Path: from the start, repeatedly the neighbour s' minimising c(s, s') + g(s') (the paper's
// extraction), as cells and cell-centre waypoints; PathSmoother turns it into local-planner input.
// Costs are exact multiples of 2^-36 m (traversal_cost.hpp), which keeps key ties exact.
//
// Typical use at 5 Hz: SetStart(robot x, y); ApplyMapChange(map, change); ComputePlan(). Calls with
// nothing changed return the cached path (~1-3 us); a start move alone costs a path extraction.
// Frame: the CostGrid's world frame; all positions in metres.
#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/common/result.hpp"
#include "nav/planning/dstar/indexed_heap.hpp"
#include "nav/planning/dstar/plan_result.hpp"
#include "nav/planning/dstar/traversal_cost.hpp"

namespace bipednav::planning {

struct DStarLiteConfig {
  TraversalCostConfig cost;        // lethal threshold, unknown handling, inflation weight
  double max_snap_distance = 0.5;  // m: how far a blocked start/goal may be moved to a free cell
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const DStarLiteConfig& config);

class DStarLite {
 public:
  static Result<DStarLite> Create(const DStarLiteConfig& config);

  /// Replaces the whole map (copied). Restarts the search.
  void SetMap(const CostGrid& map);
  /// Incremental update: `map_after` is the full new map, `change` what differs from the map this
  /// planner holds. Without a geometry change only change.changed_cells are read. With
  /// change.geometry_changed (or a geometry mismatch) the state is re-anchored or the search
  /// restarts (see above), and every cell is compared, so the report need not be complete.
  void ApplyMapChange(const CostGrid& map_after, const MapChange& change);
  /// The goal (world x, y). A goal in a different cell (after snapping) starts a new search at
  /// the next ComputePlan; re-sending a goal in the same cell keeps the search.
  void SetGoal(double x, double y);
  /// The robot position (world x, y). If its cell changed, k_m grows at the next ComputePlan.
  void SetStart(double x, double y);
  /// Repairs the search (ComputeShortestPath) and extracts the path start -> goal.
  PlanResult ComputePlan();

  const DStarLiteConfig& config() const { return config_; }
  const TraversalCostModel& cost_model() const { return model_; }
  /// The map the planner currently holds.
  const CostGrid& map() const { return map_; }

 private:
  DStarLite(const DStarLiteConfig& config, const TraversalCostModel& model);

  // Vertices are indices into a copy of the map padded by one untraversable cell on every side
  // (row-major, width pw_), so neighbour lookups need no bounds checks.
  std::uint32_t Vertex(Cell c) const {
    return static_cast<std::uint32_t>((c.j + 1) * pw_ + (c.i + 1));
  }
  Cell CellOfVertex(std::uint32_t v) const {
    return Cell{static_cast<int>(v % static_cast<std::uint32_t>(pw_)) - 1,
                static_cast<int>(v / static_cast<std::uint32_t>(pw_)) - 1};
  }
  /// c(v, v + neighbour d), traversal_cost.hpp; +inf if blocked.
  double Edge(std::uint32_t v, int d) const {
    const double fu = f_[v];
    const double fw = f_[v + off_[d]];
    if (fu == kInfCost || fw == kInfCost) return kInfCost;
    if (d >= 4 && (f_[v + side_a_[d]] == kInfCost || f_[v + side_b_[d]] == kInfCost)) return kInfCost;
    return StepCost(half_step_[d], fu, fw);
  }
  double H(Cell a, Cell b) const {
    return TraversalCostModel::Octile(std::abs(a.i - b.i), std::abs(a.j - b.j), h_side_, h_diag_);
  }
  DStarKey CalculateKey(std::uint32_t v, Cell c) const;
  void UpdateVertex(std::uint32_t v, Cell c);
  double MinSuccessorRhs(std::uint32_t v) const;
  void RebuildPaddedFactors();
  /// Applies the cost differences of `changed` (cells of map_) from map_after, then updates the
  /// vertices whose edges changed, plus the neighbourhoods of `also_affected`.
  void RepairCells(const CostGrid& map_after, const std::vector<Cell>& changed, const std::vector<Cell>& also_affected);
  /// Moves the search state into map_after's larger geometry (see grid_alignment.hpp); false if
  /// it does not embed, in which case the caller restarts the search.
  bool Reanchor(const CostGrid& map_after);
  void InitializeSearch(Cell start, Cell goal);
  void ComputeShortestPath(std::size_t* expansions);
  bool ExtractPath(PlanResult* out) const;
  /// Resolves a world position to a traversable cell (snapping); sets `status` on failure.
  std::optional<Cell> ResolveCell(double x, double y, bool* snapped, PlanStatus outside,
                                  PlanStatus blocked, PlanStatus* status) const;

  DStarLiteConfig config_;
  TraversalCostModel model_;
  CostGrid map_;
  bool have_map_ = false;
  double h_side_ = 0.0, h_diag_ = 0.0;  // quantized heuristic step costs for map_'s resolution
  int pw_ = 0;                          // padded width = map width + 2
  std::vector<double> f_;               // padded cell factors F(c), +inf on the border
  std::array<std::uint32_t, 8> off_{};     // vertex offset of neighbour d (mod 2^32)
  std::array<std::uint32_t, 8> side_a_{};  // diagonal d: offset of the side cell (u.i + di, u.j)
  std::array<std::uint32_t, 8> side_b_{};  // diagonal d: offset of the side cell (u.i, u.j + dj)
  std::array<double, 8> half_step_{};      // resolution * L(d) / 2
  std::optional<std::pair<double, double>> goal_xy_;
  std::optional<std::pair<double, double>> start_xy_;

  // Search state (valid when search_active_).
  bool search_active_ = false;
  Cell s_start_, s_goal_, s_last_;
  double k_m_ = 0.0;
  std::vector<double> g_, rhs_;
  IndexedHeap queue_;

  // Per-call bookkeeping.
  std::vector<std::uint32_t> stamp_;  // dedup of affected vertices in ApplyMapChange
  std::uint32_t stamp_counter_ = 0;
  std::size_t total_expansions_ = 0;
  std::size_t pending_vertex_updates_ = 0;
  bool pending_geometry_change_ = false;
  bool pending_restart_ = false;
  bool path_dirty_ = true;
  PlanResult last_;
};

}  // namespace bipednav::planning
