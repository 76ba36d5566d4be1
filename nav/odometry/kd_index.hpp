// K-nearest-neighbour index over a feature cloud, backed by FLANN's KD-tree (the library behind
// pcl::KdTreeFLANN; its types stay inside kd_index.cpp). Exact search, deterministic.
// Queries and distances in the cloud's frame, m.
#pragma once

#include <memory>
#include <vector>

#include "nav/odometry/feature_set.hpp"

namespace bipednav::odometry {

class KdIndex {
 public:
  KdIndex();
  ~KdIndex();
  KdIndex(KdIndex&&) noexcept;
  KdIndex& operator=(KdIndex&&) noexcept;

  /// (Re)builds the index over `cloud` (a copy of the positions is kept). Empty clouds allowed.
  void Build(const FeatureCloud& cloud);
  std::size_t size() const;

  /// The k nearest points to q (indices into the built cloud, ascending squared distance).
  /// Returns how many were found (< k if the cloud is smaller).
  int Knn(const Eigen::Vector3f& q, int k, std::vector<int>* indices, std::vector<float>* sq_dists) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bipednav::odometry
