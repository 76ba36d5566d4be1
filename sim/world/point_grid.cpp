#include "sim/world/point_grid.hpp"

namespace bipednav::sim {

PointGrid::PointGrid(const std::vector<Eigen::Vector2d>& points, double cell) : points_(points), cell_(cell) {
  if (points_.empty()) {
    start_.assign(2, 0);
    return;
  }
  Eigen::Vector2d lo = points_.front(), hi = lo;
  for (const Eigen::Vector2d& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double span = (hi - lo).maxCoeff();
  cell_ = std::max(cell_, span / (kMaxCellsPerAxis - 1));
  origin_ = lo;
  for (int a = 0; a < 2; ++a) cells_[a] = std::min(kMaxCellsPerAxis, static_cast<int>(std::floor((hi[a] - lo[a]) / cell_)) + 1);
  // Counting sort of the points by cell.
  std::vector<int> cell_of(points_.size());
  start_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] + 1, 0);
  for (std::size_t k = 0; k < points_.size(); ++k) {
    int i = 0, j = 0, unused = 0;
    CellRange(points_[k].x(), points_[k].x(), 0, i, unused);
    CellRange(points_[k].y(), points_[k].y(), 1, j, unused);
    cell_of[k] = j * cells_[0] + i;
    ++start_[cell_of[k] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  order_.resize(points_.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < points_.size(); ++k) order_[fill[cell_of[k]]++] = static_cast<int>(k);
}

double PointGrid::CellSquaredDistance(const Eigen::Vector2d& p, int i, int j) const {
  const Eigen::Vector2d lo = origin_ + cell_ * Eigen::Vector2d(i, j);
  const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(cell_);
  const Eigen::Vector2d gap = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return gap.squaredNorm();
}

double PointGrid::NearestSquaredDistance(const Eigen::Vector2d& p, const std::function<bool(int)>& accept) const {
  double best = std::numeric_limits<double>::infinity();
  if (points_.empty()) return best;
  // q: p's nearest point of the grid's box. For x in the box, |x - p|^2 >= |x - q|^2 + |q - p|^2
  // (projection onto a convex set), so the rings of cells around q's cell bound the search.
  const Eigen::Vector2d top = origin_ + cell_ * Eigen::Vector2d(cells_[0], cells_[1]);
  const Eigen::Vector2d q = p.cwiseMax(origin_).cwiseMin(top);
  const double off_sq = (q - p).squaredNorm();
  const int ci = std::clamp(static_cast<int>(std::floor((q.x() - origin_.x()) / cell_)), 0, cells_[0] - 1);
  const int cj = std::clamp(static_cast<int>(std::floor((q.y() - origin_.y()) / cell_)), 0, cells_[1] - 1);
  const int rings = std::max({ci, cells_[0] - 1 - ci, cj, cells_[1] - 1 - cj});
  for (int r = 0; r <= rings; ++r) {
    for (int j = cj - r; j <= cj + r; ++j) {
      if (j < 0 || j >= cells_[1]) continue;
      const bool full_row = r == 0 || j == cj - r || j == cj + r;
      for (int i = ci - r; i <= ci + r; i += full_row ? 1 : 2 * r) {
        if (i < 0 || i >= cells_[0] || CellSquaredDistance(p, i, j) >= best) continue;
        const int c = j * cells_[0] + i;
        for (int k = start_[c]; k < start_[c + 1]; ++k) {
          const int id = order_[k];
          if (accept(id)) best = std::min(best, (points_[id] - p).squaredNorm());
        }
      }
    }
    // Cells beyond ring r lie outside the square of rings 0..r, at least `beyond` from q.
    const double beyond = std::min({q.x() - (origin_.x() + (ci - r) * cell_), origin_.x() + (ci + r + 1) * cell_ - q.x(),
                                    q.y() - (origin_.y() + (cj - r) * cell_), origin_.y() + (cj + r + 1) * cell_ - q.y()});
    if (beyond > 0.0 && beyond * beyond + off_sq > best) break;
  }
  return best;
}

}  // namespace bipednav::sim
