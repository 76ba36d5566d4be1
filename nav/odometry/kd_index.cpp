// Backed by FLANN's single-index KD-tree (the library under pcl::KdTreeFLANN, found through the
// bipednav_pcl target). Queries go through findNeighbors directly: pcl::KdTreeFLANN's
// nearestKSearch enters an OpenMP region per query, which dominated the run time.
#include "nav/odometry/kd_index.hpp"

#include <flann/flann.hpp>

namespace bipednav::odometry {

struct KdIndex::Impl {
  std::vector<float> data;  // row-major N x 3
  std::unique_ptr<flann::KDTreeSingleIndex<flann::L2_Simple<float>>> tree;
  std::size_t size = 0;
};

KdIndex::KdIndex() : impl_(std::make_unique<Impl>()) {}
KdIndex::~KdIndex() = default;
KdIndex::KdIndex(KdIndex&&) noexcept = default;
KdIndex& KdIndex::operator=(KdIndex&&) noexcept = default;

void KdIndex::Build(const FeatureCloud& cloud) {
  impl_ = std::make_unique<Impl>();
  impl_->size = cloud.size();
  if (cloud.empty()) return;
  impl_->data.resize(cloud.size() * 3);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    impl_->data[3 * i] = cloud[i].position.x();
    impl_->data[3 * i + 1] = cloud[i].position.y();
    impl_->data[3 * i + 2] = cloud[i].position.z();
  }
  const flann::Matrix<float> m(impl_->data.data(), cloud.size(), 3);
  impl_->tree = std::make_unique<flann::KDTreeSingleIndex<flann::L2_Simple<float>>>(
      m, flann::KDTreeSingleIndexParams(/*leaf_max_size=*/10));
  impl_->tree->buildIndex();
}

std::size_t KdIndex::size() const { return impl_->size; }

int KdIndex::Knn(const Eigen::Vector3f& q, int k, std::vector<int>* indices,
                 std::vector<float>* sq_dists) const {
  indices->clear();
  sq_dists->clear();
  if (impl_->size == 0 || k <= 0) return 0;
  const int n = std::min<int>(k, static_cast<int>(impl_->size));
  std::vector<std::size_t> idx(static_cast<std::size_t>(n));
  sq_dists->resize(static_cast<std::size_t>(n));
  flann::KNNSimpleResultSet<float> result(static_cast<std::size_t>(n));
  result.clear();
  impl_->tree->findNeighbors(result, q.data(), flann::SearchParams(-1, 0.0f, true));
  result.copy(idx.data(), sq_dists->data(), static_cast<std::size_t>(n), true);
  indices->resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) (*indices)[static_cast<std::size_t>(i)] = static_cast<int>(idx[static_cast<std::size_t>(i)]);
  return n;
}

}  // namespace bipednav::odometry
