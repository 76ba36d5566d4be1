// A 2-D grid of costmap_2d-style cost values (see cost_values.hpp) with its geometry, plus the
// change report each map update produces so that incremental planners (D* Lite) repair only the
// cells that changed.
#pragma once

#include <cstdint>
#include <vector>

#include "nav/common/cost_values.hpp"
#include "nav/common/grid_geometry.hpp"

namespace bipednav {

struct CostGrid {
  GridGeometry geometry;
  std::vector<std::uint8_t> cells;  // row-major, geometry.size() entries

  CostGrid() = default;
  CostGrid(const GridGeometry& g, std::uint8_t fill) : geometry(g), cells(g.size(), fill) {}

  std::uint8_t At(const Cell& c) const { return cells[geometry.Index(c)]; }
  std::uint8_t& At(const Cell& c) { return cells[geometry.Index(c)]; }
};

/// What one map update changed. When `geometry_changed` is set (the map grew or moved), cell
/// indices refer to the new geometry and consumers must re-anchor their state; otherwise
/// `changed_cells` lists exactly the cells whose cost differs from the previous update.
struct MapChange {
  bool geometry_changed = false;
  GridGeometry old_geometry;            // valid when geometry_changed
  std::vector<Cell> changed_cells;      // in the new geometry
};

}  // namespace bipednav
