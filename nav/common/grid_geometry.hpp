// Geometry of a 2-D regular grid in a world-fixed frame (the odometry/map frame).
// Cell (i, j): i is the column along +x, j the row along +y. Cell (0, 0) covers
// [origin_x, origin_x + resolution) x [origin_y, origin_y + resolution). Row-major storage:
// index = j * width + i. Resolution in metres per cell.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>

namespace bipednav {

struct Cell {
  int i = 0;  // column (x)
  int j = 0;  // row (y)
  bool operator==(const Cell& o) const { return i == o.i && j == o.j; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
};

struct GridGeometry {
  double resolution = 0.1;  // m per cell
  double origin_x = 0.0;    // world x of the lower-left corner of cell (0,0), m
  double origin_y = 0.0;    // world y of the lower-left corner of cell (0,0), m
  int width = 0;            // cells along x
  int height = 0;           // cells along y

  std::size_t size() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  bool Contains(const Cell& c) const { return c.i >= 0 && c.j >= 0 && c.i < width && c.j < height; }
  std::size_t Index(const Cell& c) const {
    return static_cast<std::size_t>(c.j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.i);
  }
  Cell CellOf(std::size_t index) const {
    return Cell{static_cast<int>(index % static_cast<std::size_t>(width)),
                static_cast<int>(index / static_cast<std::size_t>(width))};
  }

  /// The cell containing a world point, even if outside the grid (check with Contains).
  Cell WorldToCellUnchecked(double x, double y) const {
    return Cell{static_cast<int>(std::floor((x - origin_x) / resolution)),
                static_cast<int>(std::floor((y - origin_y) / resolution))};
  }
  std::optional<Cell> WorldToCell(double x, double y) const {
    const Cell c = WorldToCellUnchecked(x, y);
    if (!Contains(c)) return std::nullopt;
    return c;
  }
  /// World coordinates of a cell's centre.
  double CellCenterX(int i) const { return origin_x + (i + 0.5) * resolution; }
  double CellCenterY(int j) const { return origin_y + (j + 0.5) * resolution; }
};

}  // namespace bipednav
