// Integer line traversal (Bresenham) between two grid cells, both ends included, in order from
// `from` to `to`. Used by the obstacle layer's ray-tracing (clearing) step.
#pragma once

#include <cstdlib>

#include "nav/common/grid_geometry.hpp"

namespace bipednav::mapping {

/// Calls visit(Cell) for every cell of the 8-connected Bresenham line from `from` to `to`.
template <typename Visit>
void TraceLine(const Cell& from, const Cell& to, Visit&& visit) {
  const int dx = std::abs(to.i - from.i);
  const int dy = -std::abs(to.j - from.j);
  const int sx = from.i < to.i ? 1 : -1;
  const int sy = from.j < to.j ? 1 : -1;
  int err = dx + dy;
  Cell c = from;
  while (true) {
    visit(c);
    if (c == to) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      c.i += sx;
    }
    if (e2 <= dx) {
      err += dx;
      c.j += sy;
    }
  }
}

}  // namespace bipednav::mapping
