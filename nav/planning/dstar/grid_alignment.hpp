// How an old grid geometry embeds in a new one after the map grew (MapChange::geometry_changed).
#pragma once

#include <cmath>
#include <optional>

#include "nav/common/grid_geometry.hpp"

namespace bipednav::planning {

/// The offset (di, dj) with old cell (i, j) == new cell (i + di, j + dj), when both grids have the
/// same resolution, their cell borders coincide (origin shift a whole number of cells, to 1e-6
/// of a cell) and the old grid lies fully inside the new one; nullopt otherwise (e.g. a rolling
/// window that dropped cells, or a resolution change).
inline std::optional<Cell> EmbeddingOffset(const GridGeometry& old_g, const GridGeometry& new_g) {
  if (old_g.resolution != new_g.resolution || !(new_g.resolution > 0.0)) return std::nullopt;
  const double fx = (old_g.origin_x - new_g.origin_x) / new_g.resolution;
  const double fy = (old_g.origin_y - new_g.origin_y) / new_g.resolution;
  if (!std::isfinite(fx) || !std::isfinite(fy) || std::abs(fx) > 1e9 || std::abs(fy) > 1e9) return std::nullopt;
  const double rx = std::round(fx), ry = std::round(fy);
  if (std::abs(fx - rx) > 1e-6 || std::abs(fy - ry) > 1e-6) return std::nullopt;
  const Cell off{static_cast<int>(rx), static_cast<int>(ry)};
  if (off.i < 0 || off.j < 0 || off.i + old_g.width > new_g.width || off.j + old_g.height > new_g.height) {
    return std::nullopt;
  }
  return off;
}

}  // namespace bipednav::planning
