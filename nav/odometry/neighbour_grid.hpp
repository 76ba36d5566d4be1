// Exact radius-bounded k-nearest-neighbour search over a feature cloud, for LOAM's map
// correspondences (correspondences.hpp), on a dense grid of cubic cells over the cloud's bounding
// box: building it is one counting sort (O(n), no tree to divide every sweep, which the KD-tree
// this replaced spent a tenth of LOAM's time on), and a query visits only the cells within the
// radius. The search is exhaustive inside the radius: the answer is the same as any exact k-NN
// search filtered to the radius (tested against brute force), whatever the cell size.
// Queries and distances in the cloud's frame, m; squared distances in float, summed x, y, z.
#pragma once

#include <cstdint>
#include <vector>

#include "nav/odometry/feature_set.hpp"

namespace bipednav::odometry {

class NeighbourGrid {
 public:
  /// (Re)builds the grid over `cloud` (a copy of the positions is kept) with cells of `cell` m
  /// (grown when the bounding box would need more than about four million cells). Empty clouds
  /// allowed.
  void Build(const FeatureCloud& cloud, double cell);
  std::size_t size() const { return points_.size(); }

  /// The (at most k) nearest points within `radius` of q: indices into the built cloud by
  /// ascending squared distance (equal distances: lower index first). Returns how many.
  int KnnWithin(const Eigen::Vector3f& q, int k, double radius, std::vector<int>* indices,
                std::vector<float>* sq_dists) const;

 private:
  struct Entry {
    float x, y, z;
    int index;  // into the built cloud
  };
  std::vector<Entry> points_;        // sorted by cell
  std::vector<std::uint32_t> start_;  // points_ of cell c: [start_[c], start_[c + 1])
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();  // corner of cell (0, 0, 0)
  float cell_ = 1.0f;
  int nx_ = 0, ny_ = 0, nz_ = 0;
};

}  // namespace bipednav::odometry
