// World-fixed copying between two grids of the same resolution whose origins lie on the same
// lattice (they differ by whole cells): used when the global map grows and when the local map's
// rolling window moves, so a cell keeps its value as long as its world square stays in the map.
#pragma once

#include <cstdint>
#include <vector>

#include "nav/common/cost_grid.hpp"

namespace bipednav::mapping {

/// Whole-cell offset of `from`'s cell (0,0) in `to`'s cells: cell c of `from` is cell
/// (c.i + di, c.j + dj) of `to`. Origins are rounded to the nearest cell.
void LatticeOffset(const GridGeometry& from, const GridGeometry& to, int* di, int* dj);

/// Returns `cells` (laid out by `from`) re-laid out by `to`, world-fixed; new cells get `fill`.
std::vector<std::uint8_t> ResampleWorldFixed(const std::vector<std::uint8_t>& cells, const GridGeometry& from,
                                             const GridGeometry& to, std::uint8_t fill);

/// Geometry with the given resolution whose origin is a whole multiple of the resolution
/// (the world lattice all our maps share) and which covers [min_x, max_x] x [min_y, max_y].
GridGeometry LatticeGeometry(double resolution, double min_x, double min_y, double max_x, double max_y);

}  // namespace bipednav::mapping
