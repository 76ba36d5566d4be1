// Inflation layer (costmap_2d's InflationLayer): spreads decaying cost around lethal cells.
// With d the Euclidean distance (m) between the centres of a cell and of its nearest lethal cell:
//   d == 0                          → 254 (lethal, the obstacle itself)
//   0 < d <= inscribed_radius       → 253 (inscribed: the robot centred here touches it)
//   inscribed_radius < d <= inflation_radius
//                                   → floor(252 · exp(−cost_scaling_factor · (d − inscribed_radius)))
//   d > inflation_radius            → nothing (the cell keeps the lower layers' cost)
// which is costmap_2d's computeCost() (comparisons with 1e-9 m slack, so whole-cell distances
// such as 11 × 0.05 m land on the intended side). inscribed_radius is the footprint radius
// (`robot_radius`).
// The layer writes max(current, inflated) into the master, except that never-observed cells
// (255) are overwritten by inflated costs >= 253 only, as costmap_2d does.
// Implementation: a precomputed kernel of costs by cell offset is stamped around every lethal
// cell that has a non-lethal 4-neighbour (the nearest lethal cell of any non-lethal cell is such
// a boundary cell), so the cost is O(boundary cells × kernel cells). UpdateBounds grows the dirty
// window by inflation_radius so costs around changed cells are recomputed exactly.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "nav/common/result.hpp"
#include "nav/mapping/costmap_layer.hpp"

namespace bipednav::mapping {

struct InflationLayerConfig {
  double robot_radius = 0.30;         // m, footprint (inscribed) radius of the robot
  double inflation_radius = 0.55;     // m, costs reach this far from lethal cells
  double cost_scaling_factor = 10.0;  // 1/m, exponential decay rate
};

/// Ok, or an error naming the first bad field (what Create checks).
Result<void> Validate(const InflationLayerConfig& config);

/// The formula above, for a distance d in metres.
std::uint8_t InflationCost(double d, const InflationLayerConfig& config);

class InflationLayer : public CostmapLayer {
 public:
  /// Validates robot_radius >= 0, inflation_radius >= robot_radius, cost_scaling_factor > 0.
  static Result<std::unique_ptr<InflationLayer>> Create(const InflationLayerConfig& config);

  void MatchGeometry(const GridGeometry& geometry) override;
  void UpdateBounds(const Pose2D& robot, WorldBounds* bounds) override;
  void UpdateCosts(CostGrid* master, const CellWindow& window) override;

 private:
  struct KernelCell {
    int di;
    int dj;
    std::uint8_t cost;
  };
  explicit InflationLayer(const InflationLayerConfig& config) : config_(config) {}

  InflationLayerConfig config_;
  double resolution_ = 0.0;
  int radius_cells_ = 0;
  std::vector<KernelCell> kernel_;  // all offsets with a non-zero cost, (0,0) excluded
  std::vector<int> boundary_;       // scratch: indices of boundary lethal cells
};

}  // namespace bipednav::mapping
