// Supercover traversal of the segment between two cell centres: every grid cell whose closed
// square the segment touches, including both side cells where it passes exactly through a grid
// corner. Exact integer arithmetic (cells are unit squares centred on integer (i, j)).
#pragma once

#include <cstdlib>

#include "nav/common/grid_geometry.hpp"

namespace bipednav::planning {

/// Calls visit(Cell) for every cell touched by the segment from the centre of `a` to the centre
/// of `b` (a first, b last). Stops early and returns false as soon as visit returns false.
template <typename Visit>
bool ForEachSupercoverCell(Cell a, Cell b, Visit&& visit) {
  const int dx = std::abs(b.i - a.i);
  const int dy = std::abs(b.j - a.j);
  const int sx = b.i > a.i ? 1 : -1;
  const int sy = b.j > a.j ? 1 : -1;
  Cell c = a;
  if (!visit(c)) return false;
  int kx = 0;  // vertical cell borders crossed so far
  int ky = 0;  // horizontal cell borders crossed so far
  while (kx < dx || ky < dy) {
    // The segment crosses its next vertical border at t = (kx + 1/2) / dx and its next
    // horizontal border at t = (ky + 1/2) / dy; compare (2kx + 1) * dy with (2ky + 1) * dx.
    const long tx = kx < dx ? static_cast<long>(2 * kx + 1) * dy : -1;
    const long ty = ky < dy ? static_cast<long>(2 * ky + 1) * dx : -1;
    if (ky >= dy || (kx < dx && tx < ty)) {
      c.i += sx;
      ++kx;
    } else if (kx >= dx || ty < tx) {
      c.j += sy;
      ++ky;
    } else {  // through a corner: touch both side cells, then go diagonally
      if (!visit(Cell{c.i + sx, c.j})) return false;
      if (!visit(Cell{c.i, c.j + sy})) return false;
      c.i += sx;
      c.j += sy;
      ++kx;
      ++ky;
    }
    if (!visit(c)) return false;
  }
  return true;
}

}  // namespace bipednav::planning
