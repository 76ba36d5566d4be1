// A uniform 2D grid over fixed points (static obstacles' and geoms' centres, metres, world frame)
// for per-step queries near the robot (the safety monitor's clearance, World's near colliders),
// so that they visit the points near it instead of all of them: the nearest accepted point
// (exact, by rings of cells outwards) and every point in a box (a superset: all points of the
// cells the box overlaps). The grid spans the points' bounding box with square cells of at least
// `cell` metres, at most kMaxCellsPerAxis per axis (wider cells for a wider spread); queries may
// lie anywhere, inside or outside it.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace bipednav::sim {

class PointGrid {
 public:
  static constexpr int kMaxCellsPerAxis = 256;

  /// Points are referred to by their index in `points`. `cell` > 0 (m).
  PointGrid(const std::vector<Eigen::Vector2d>& points, double cell);

  /// The smallest squared distance from `p` to a point i with accept(i), or +inf when none is
  /// accepted. Visits rings of cells outwards and stops once a ring cannot hold a nearer point.
  double NearestSquaredDistance(const Eigen::Vector2d& p, const std::function<bool(int)>& accept) const;

  /// Calls visit(i) for every point whose cell overlaps the box [lo, hi] (a superset of the points
  /// inside it), each point once, in an order that depends only on the grid and the box.
  template <typename Visit>
  void ForEachInBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Visit&& visit) const {
    int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
    if (points_.empty() || !CellRange(lo.x(), hi.x(), 0, i0, i1) || !CellRange(lo.y(), hi.y(), 1, j0, j1)) return;
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const int c = j * cells_[0] + i;
        for (int k = start_[c]; k < start_[c + 1]; ++k) visit(order_[k]);
      }
    }
  }

  double cell() const { return cell_; }
  int cells_x() const { return cells_[0]; }
  int cells_y() const { return cells_[1]; }

 private:
  // The cells [first, last] along `axis` that [a, b] overlaps; false when none does.
  bool CellRange(double a, double b, int axis, int& first, int& last) const {
    const double fa = std::floor((a - origin_[axis]) / cell_), fb = std::floor((b - origin_[axis]) / cell_);
    if (!(fb >= 0.0) || !(fa <= cells_[axis] - 1.0)) return false;
    first = static_cast<int>(std::max(fa, 0.0));
    last = static_cast<int>(std::min(fb, cells_[axis] - 1.0));
    return true;
  }
  // Squared distance from p to the box of cell (i, j).
  double CellSquaredDistance(const Eigen::Vector2d& p, int i, int j) const;

  std::vector<Eigen::Vector2d> points_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  // lower corner of cell (0, 0)
  double cell_ = 1.0;
  int cells_[2] = {1, 1};
  std::vector<int> start_;  // per cell (row-major, x fastest): its first entry in order_; one past the end last
  std::vector<int> order_;  // point indices grouped by cell
};

}  // namespace bipednav::sim
