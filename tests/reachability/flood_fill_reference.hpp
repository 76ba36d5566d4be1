// An independent reachability reference for tests: a 4-connected flood fill over 2 cm cells of a
// clearance field, nothing shared with the A* route search but the field itself.
#pragma once

#include <Eigen/Core>
#include <queue>
#include <vector>

#include "sim/reachability/clearance_field.hpp"

namespace bipednav::sim {

/// True when the cell of `b` is reached from the cell of `a` through cells whose centres keep
/// clearance >= threshold (threshold >= r + 1 cm: the straight segment between two neighbouring
/// free centres, 2 cm long, then keeps clearance >= r).
inline bool FloodFillReaches(const ClearanceField& field, const PlanarBounds& w, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b, double threshold) {
  const double res = 0.02;
  const int nx = static_cast<int>((w.max.x() - w.min.x()) / res), ny = static_cast<int>((w.max.y() - w.min.y()) / res);
  auto center = [&](int i, int j) -> Eigen::Vector2d { return w.min + res * Eigen::Vector2d(i + 0.5, j + 0.5); };
  auto cell = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2i(static_cast<int>((p.x() - w.min.x()) / res), static_cast<int>((p.y() - w.min.y()) / res));
  };
  std::vector<char> seen(static_cast<std::size_t>(nx) * ny, 0);
  std::queue<Eigen::Vector2i> q;
  const Eigen::Vector2i from = cell(a), target = cell(b);
  q.push(from);
  seen[static_cast<std::size_t>(from.y()) * nx + from.x()] = 1;
  while (!q.empty()) {
    const Eigen::Vector2i c = q.front();
    q.pop();
    if (c.x() == target.x() && c.y() == target.y()) return true;
    const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int i = c.x() + di[k], j = c.y() + dj[k];
      if (i < 0 || j < 0 || i >= nx || j >= ny || seen[static_cast<std::size_t>(j) * nx + i]) continue;
      seen[static_cast<std::size_t>(j) * nx + i] = 1;
      if (field.At(center(i, j)) >= threshold) q.push({i, j});
    }
  }
  return false;
}

inline bool FloodFillReaches(const ClearanceField& field, const Walls& w, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b, double threshold) {
  return FloodFillReaches(field, PlanarBounds{w.min, w.max}, a, b, threshold);
}

}  // namespace bipednav::sim
