#include "nav/odometry/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::odometry {
namespace {

constexpr double kMaxCells = 4.0e6;

int CellOf(float v, float origin, float cell, int n) {
  const int i = static_cast<int>(std::floor((v - origin) / cell));
  return std::clamp(i, 0, n - 1);
}

}  // namespace

void NeighbourGrid::Build(const FeatureCloud& cloud, double cell) {
  points_.clear();
  start_.clear();
  nx_ = ny_ = nz_ = 0;
  if (cloud.empty()) return;
  Eigen::Vector3f lo = cloud.front().position, hi = lo;
  for (const FeaturePoint& p : cloud) {
    lo = lo.cwiseMin(p.position);
    hi = hi.cwiseMax(p.position);
  }
  double c = std::max(cell, 1e-3);
  const Eigen::Vector3d extent = (hi - lo).cast<double>();
  const auto cells = [&](double size) {
    return (std::floor(extent.x() / size) + 1.0) * (std::floor(extent.y() / size) + 1.0) * (std::floor(extent.z() / size) + 1.0);
  };
  while (cells(c) > kMaxCells) c *= 1.5;
  cell_ = static_cast<float>(c);
  origin_ = lo;
  nx_ = static_cast<int>(std::floor(extent.x() / c)) + 1;
  ny_ = static_cast<int>(std::floor(extent.y() / c)) + 1;
  nz_ = static_cast<int>(std::floor(extent.z() / c)) + 1;
  const std::size_t total = static_cast<std::size_t>(nx_) * ny_ * nz_;
  std::vector<std::uint32_t> cell_of(cloud.size());
  start_.assign(total + 1, 0);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud[i].position;
    const std::size_t idx = (static_cast<std::size_t>(CellOf(p.z(), origin_.z(), cell_, nz_)) * ny_ +
                             static_cast<std::size_t>(CellOf(p.y(), origin_.y(), cell_, ny_))) * nx_ +
                            static_cast<std::size_t>(CellOf(p.x(), origin_.x(), cell_, nx_));
    cell_of[i] = static_cast<std::uint32_t>(idx);
    ++start_[idx + 1];
  }
  for (std::size_t c2 = 0; c2 < total; ++c2) start_[c2 + 1] += start_[c2];
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  points_.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {  // in index order: each cell's points ascend
    const Eigen::Vector3f& p = cloud[i].position;
    points_[fill[cell_of[i]]++] = Entry{p.x(), p.y(), p.z(), static_cast<int>(i)};
  }
}

int NeighbourGrid::KnnWithin(const Eigen::Vector3f& q, int k, double radius, std::vector<int>* indices,
                             std::vector<float>* sq_dists) const {
  indices->clear();
  sq_dists->clear();
  if (points_.empty() || k <= 0 || !(radius >= 0.0)) return 0;
  const double r2 = radius * radius;
  const float r = static_cast<float>(radius);
  // Cells overlapping the query's box; a box entirely outside the grid has no points.
  int lo[3], hi[3];
  const int n[3] = {nx_, ny_, nz_};
  for (int a = 0; a < 3; ++a) {
    const float o = origin_(a);
    const float top = o + cell_ * static_cast<float>(n[a]);
    if (q(a) + r < o || q(a) - r > top) return 0;
    lo[a] = CellOf(q(a) - r, o, cell_, n[a]);
    hi[a] = CellOf(q(a) + r, o, cell_, n[a]);
  }
  // The overlapping cells nearest first, so the search can stop at the first cell farther than
  // the k-th point found (a cell's gap is at most the distance of any of its points).
  thread_local std::vector<std::pair<float, std::uint32_t>> cells;
  cells.clear();
  const auto gap = [&](int a, int i) {  // distance from q to cell i's slab along axis a (0 inside)
    const float c0 = origin_(a) + cell_ * static_cast<float>(i), c1 = c0 + cell_;
    return q(a) < c0 ? c0 - q(a) : (q(a) > c1 ? q(a) - c1 : 0.0f);
  };
  const float r2_cells = static_cast<float>(r2) * 1.0001f;  // (margin: float rounding of the gaps)
  for (int iz = lo[2]; iz <= hi[2]; ++iz) {
    const float gz = gap(2, iz);
    for (int iy = lo[1]; iy <= hi[1]; ++iy) {
      const float gy = gap(1, iy);
      const float gzy = gz * gz + gy * gy;
      if (gzy > r2_cells) continue;
      const std::size_t row = (static_cast<std::size_t>(iz) * ny_ + static_cast<std::size_t>(iy)) * nx_;
      for (int ix = lo[0]; ix <= hi[0]; ++ix) {
        const float gx = gap(0, ix);
        const std::size_t c = row + static_cast<std::size_t>(ix);
        if (gzy + gx * gx > r2_cells || start_[c] == start_[c + 1]) continue;
        cells.emplace_back(gzy + gx * gx, static_cast<std::uint32_t>(c));
      }
    }
  }
  std::sort(cells.begin(), cells.end());
  // (double)d > r2 for a float d is d > the largest float not above r2: one float compare.
  float r2_below = static_cast<float>(r2);
  if (static_cast<double>(r2_below) > r2) r2_below = std::nextafter(r2_below, -INFINITY);
  float limit = r2_below;
  const float qx = q.x(), qy = q.y(), qz = q.z();
  int count = 0;
  indices->resize(static_cast<std::size_t>(k));
  sq_dists->resize(static_cast<std::size_t>(k));
  int* best_i = indices->data();
  float* best_d = sq_dists->data();
  for (const auto& [cell_gap2, c] : cells) {
    if (count == k && cell_gap2 > best_d[k - 1] * 1.0001f + 1e-12f) break;
    const std::uint32_t end = start_[c + 1];
    for (std::uint32_t j = start_[c]; j < end; ++j) {
      const Entry& e = points_[j];
      const float dx = e.x - qx, dy = e.y - qy, dz = e.z - qz;
      float d = 0.0f;
      d += dx * dx;
      d += dy * dy;
      d += dz * dz;
      if (d > limit) continue;  // beyond the radius, or (k found) beyond the k-th
      if (count == k && d == best_d[k - 1] && e.index > best_i[k - 1]) continue;
      int pos = count < k ? count++ : k - 1;
      while (pos > 0 && (best_d[pos - 1] > d || (best_d[pos - 1] == d && best_i[pos - 1] > e.index))) {
        best_d[pos] = best_d[pos - 1];
        best_i[pos] = best_i[pos - 1];
        --pos;
      }
      best_d[pos] = d;
      best_i[pos] = e.index;
      if (count == k) limit = best_d[k - 1];  // (<= r2_below: every point kept passed it)
    }
  }
  indices->resize(static_cast<std::size_t>(count));
  sq_dists->resize(static_cast<std::size_t>(count));
  return count;
}

}  // namespace bipednav::odometry
