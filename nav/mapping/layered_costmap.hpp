// A master cost grid plus the ordered layers that write it (Nav2's LayeredCostmap, without ROS).
//
// Update(robot):
//   1. every layer grows the dirty WorldBounds (UpdateBounds), in order;
//   2. the bounds become a CellWindow clamped to the grid (the whole grid right after a geometry
//      change);
//   3. the master is reset to `default_cost` inside the window and every layer writes its costs
//      there (UpdateCosts), in order;
//   4. the window is diffed against its previous content → MapChange.changed_cells lists exactly
//      the cells whose cost changed (row-major order).
// After SetGeometry() (growth or rolling) the next MapChange has geometry_changed = true,
// old_geometry set, and changed_cells lists the cells (new geometry) whose cost differs from the
// cost of the same world cell before the move; world cells that were not in the old map are
// compared against `default_cost`.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "nav/common/cost_grid.hpp"
#include "nav/mapping/costmap_layer.hpp"

namespace bipednav::mapping {

class LayeredCostmap {
 public:
  LayeredCostmap(const GridGeometry& geometry, std::uint8_t default_cost);

  /// Appends a layer (updated after the existing ones) and matches it to the current geometry.
  CostmapLayer* AddLayer(std::unique_ptr<CostmapLayer> layer);

  /// Moves/resizes the grid on the same world lattice and resolution, keeping world-fixed cells.
  void SetGeometry(const GridGeometry& geometry);

  MapChange Update(const Pose2D& robot);

  const CostGrid& grid() const { return master_; }
  std::uint8_t default_cost() const { return default_cost_; }
  /// The window written by the last Update (empty if nothing changed).
  const CellWindow& last_window() const { return last_window_; }

 private:
  CellWindow WindowOf(const WorldBounds& bounds) const;

  CostGrid master_;
  std::uint8_t default_cost_;
  std::vector<std::unique_ptr<CostmapLayer>> layers_;
  bool geometry_changed_ = false;
  GridGeometry old_geometry_;
  CellWindow last_window_;
  std::vector<std::uint8_t> before_;  // scratch: window content before the update
};

}  // namespace bipednav::mapping
