// The layer contract (as Nav2's costmap_2d layers): on each map update, every layer first grows
// a dirty window with UpdateBounds(), then the master grid is reset inside the window and every
// layer, in order, writes its costs there with UpdateCosts(). Cells outside the window are
// untouched, which is what makes the reported MapChange cheap and exact.
#pragma once

#include <algorithm>
#include <limits>

#include "nav/common/cost_grid.hpp"
#include "nav/common/pose2d.hpp"

namespace bipednav::mapping {

/// Axis-aligned world rectangle (odometry frame, m); empty when min > max.
struct WorldBounds {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();

  bool empty() const { return min_x > max_x || min_y > max_y; }
  void Expand(double x, double y) {
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  }
};

/// Inclusive cell rectangle [min_i, max_i] x [min_j, max_j]; empty when min > max.
struct CellWindow {
  int min_i = 0;
  int min_j = 0;
  int max_i = -1;
  int max_j = -1;

  bool empty() const { return min_i > max_i || min_j > max_j; }
  bool Contains(const Cell& c) const { return c.i >= min_i && c.i <= max_i && c.j >= min_j && c.j <= max_j; }
  static CellWindow Whole(const GridGeometry& g) { return CellWindow{0, 0, g.width - 1, g.height - 1}; }
};

class CostmapLayer {
 public:
  virtual ~CostmapLayer() = default;

  /// The master grid moved or grew (world-fixed lattice, same resolution). The layer must keep
  /// its content at the same world cells; new cells start as "never observed".
  virtual void MatchGeometry(const GridGeometry& geometry) = 0;

  /// Grows `bounds` by the world area whose costs this layer will change in this update.
  /// `robot` is the robot pose in the odometry frame.
  virtual void UpdateBounds(const Pose2D& robot, WorldBounds* bounds) = 0;

  /// Writes this layer's costs into `master` inside `window` (already clamped to the grid).
  virtual void UpdateCosts(CostGrid* master, const CellWindow& window) = 0;
};

}  // namespace bipednav::mapping
