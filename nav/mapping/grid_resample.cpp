#include "nav/mapping/grid_resample.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace bipednav::mapping {

void LatticeOffset(const GridGeometry& from, const GridGeometry& to, int* di, int* dj) {
  *di = static_cast<int>(std::lround((from.origin_x - to.origin_x) / to.resolution));
  *dj = static_cast<int>(std::lround((from.origin_y - to.origin_y) / to.resolution));
}

std::vector<std::uint8_t> ResampleWorldFixed(const std::vector<std::uint8_t>& cells, const GridGeometry& from,
                                             const GridGeometry& to, std::uint8_t fill) {
  std::vector<std::uint8_t> out(to.size(), fill);
  int di = 0;
  int dj = 0;
  LatticeOffset(from, to, &di, &dj);
  // Overlap in `from` cells: i in [i0, i1), j in [j0, j1).
  const int i0 = std::max(0, -di);
  const int i1 = std::min(from.width, to.width - di);
  const int j0 = std::max(0, -dj);
  const int j1 = std::min(from.height, to.height - dj);
  if (i0 >= i1 || j0 >= j1) return out;
  for (int j = j0; j < j1; ++j) {
    const std::uint8_t* src = cells.data() + from.Index(Cell{i0, j});
    std::uint8_t* dst = out.data() + to.Index(Cell{i0 + di, j + dj});
    std::memcpy(dst, src, static_cast<std::size_t>(i1 - i0));
  }
  return out;
}

GridGeometry LatticeGeometry(double resolution, double min_x, double min_y, double max_x, double max_y) {
  GridGeometry g;
  g.resolution = resolution;
  const long i0 = static_cast<long>(std::floor(min_x / resolution));
  const long j0 = static_cast<long>(std::floor(min_y / resolution));
  const long i1 = static_cast<long>(std::floor(max_x / resolution));
  const long j1 = static_cast<long>(std::floor(max_y / resolution));
  g.origin_x = static_cast<double>(i0) * resolution;
  g.origin_y = static_cast<double>(j0) * resolution;
  g.width = static_cast<int>(std::max(1L, i1 - i0 + 1));
  g.height = static_cast<int>(std::max(1L, j1 - j0 + 1));
  return g;
}

}  // namespace bipednav::mapping
