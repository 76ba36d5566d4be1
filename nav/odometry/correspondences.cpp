#include "nav/odometry/correspondences.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace bipednav::odometry {
namespace {

// Re-expresses target geometry in the estimate's frame (registration.hpp contract).
struct Anchor {
  Eigen::Isometry3d inv;
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  Eigen::Matrix3f Rf;
  Eigen::Vector3f tf;
  explicit Anchor(const Eigen::Isometry3d& T)
      : inv(T.inverse()), R(T.linear()), t(T.translation()), Rf(T.linear().cast<float>()), tf(T.translation().cast<float>()) {}
  Eigen::Vector3f ToTarget(const Eigen::Vector3f& p) const { return Rf * p + tf; }
  void AddLine(const Eigen::Vector3f& p, const Eigen::Vector3d& a, const Eigen::Vector3d& u,
               RegistrationProblem* pr) const {
    pr->lines.push_back(LineResidual{p.cast<double>(), inv * a, R.transpose() * u});
  }
  void AddPlane(const Eigen::Vector3f& p, const Eigen::Vector3d& n, double d, RegistrationProblem* pr) const {
    pr->planes.push_back(PlaneResidual{p.cast<double>(), R.transpose() * n, d + n.dot(t)});
  }
};

Eigen::Vector3d Pos(const FeatureCloud& c, int i) { return c[static_cast<std::size_t>(i)].position.cast<double>(); }

}  // namespace

namespace {

// The k nearest points of `cloud` to q analysed by their covariance (mean, eigen-decomposition);
// false when fewer than k lie within max_distance (then the k nearest are not all within it).
struct Neighbourhood {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  std::vector<int> idx;
  std::vector<float> d2;
  bool Find(const IndexedCloud& cloud, const Eigen::Vector3f& q, const CorrespondenceConfig& config) {
    const int k = config.knn;
    if (cloud.index.KnnWithin(q, k, config.max_distance, &idx, &d2) < k) return false;
    mean.setZero();
    for (int i : idx) mean += Pos(cloud.cloud, i);
    mean /= static_cast<double>(idx.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int i : idx) {
      const Eigen::Vector3d d = Pos(cloud.cloud, i) - mean;
      cov += d * d.transpose();
    }
    eig.computeDirect(cov / static_cast<double>(idx.size()));
    return true;
  }
};

// A plane patch of the plane map around q (unit normal n, offset d: n.y + d = 0), levelled when
// floor-like; false when the neighbourhood is not a plane.
bool PlanePatch(const IndexedCloud& map_planes, const Eigen::Vector3f& q, const CorrespondenceConfig& config,
                Neighbourhood* nb, Eigen::Vector3d* n, double* d) {
  if (!nb->Find(map_planes, q, config)) return false;
  // A line, not a patch: too narrow, absolutely or for its length (a far floor ring's points are
  // nearly collinear; the "plane" through them turns freely about the ring).
  const Eigen::Vector3d& ev = nb->eig.eigenvalues();
  if (ev(1) < config.min_plane_spread * config.min_plane_spread || ev(1) < config.min_plane_aspect * ev(2)) return false;
  *n = nb->eig.eigenvectors().col(0);
  *d = -n->dot(nb->mean);
  for (int i : nb->idx) {
    if (std::abs(n->dot(Pos(map_planes.cloud, i)) + *d) > config.plane_fit_tolerance) return false;
  }
  if (std::abs(n->z()) >= std::cos(config.level_patch_angle_deg * M_PI / 180.0)) {
    // A floor-like patch: level it through its mean (its tilt is range noise, and a tilted floor
    // patch would pull the estimate horizontally).
    *n = Eigen::Vector3d(0.0, 0.0, n->z() >= 0.0 ? 1.0 : -1.0);
    *d = -n->dot(nb->mean);
  }
  return true;
}

}  // namespace

void FindScanToMap(const FeatureCloud& edges, const FeatureCloud& planes, const IndexedCloud& map_edges,
                   const IndexedCloud& map_planes, const Eigen::Isometry3d& estimate,
                   const CorrespondenceConfig& config, RegistrationProblem* problem, ParallelFor* pool) {
  const Anchor anchor(estimate);
  // Source point i (edges first, then planes) yields at most one residual, kept in its own slot.
  enum Kind : char { kNone = 0, kLine = 1, kPlane = 2 };
  const int num_edges = static_cast<int>(edges.size());
  const int n = num_edges + static_cast<int>(planes.size());
  std::vector<char> kind(static_cast<std::size_t>(n), kNone);
  std::vector<LineResidual> lines(static_cast<std::size_t>(num_edges));
  std::vector<PlaneResidual> plane_slots(static_cast<std::size_t>(n));
  const auto match = [&](int begin, int end) {
    Neighbourhood nb;
    Eigen::Vector3d normal;
    double d = 0.0;
    RegistrationProblem one;
    for (int i = begin; i < end; ++i) {
      one.lines.clear();
      one.planes.clear();
      if (i >= num_edges) {
        const FeaturePoint& f = planes[static_cast<std::size_t>(i - num_edges)];
        if (PlanePatch(map_planes, anchor.ToTarget(f.position), config, &nb, &normal, &d)) anchor.AddPlane(f.position, normal, d, &one);
      } else {
        const FeaturePoint& f = edges[static_cast<std::size_t>(i)];
        const Eigen::Vector3f q = anchor.ToTarget(f.position);
        // An "edge" lying on a mapped surface is range noise on that surface (grazing rings on a
        // wall): its map "lines" travel with the sensor and would hold the estimate back. It is
        // matched to the surface instead.
        if (PlanePatch(map_planes, q, config, &nb, &normal, &d) &&
            std::abs(normal.dot(q.cast<double>()) + d) <= config.plane_fit_tolerance) {
          anchor.AddPlane(f.position, normal, d, &one);
        } else if (config.use_edges && nb.Find(map_edges, q, config) &&
                   nb.eig.eigenvalues()(2) >= config.line_eigen_ratio * nb.eig.eigenvalues()(1)) {
          anchor.AddLine(f.position, nb.mean, nb.eig.eigenvectors().col(2), &one);
        }
      }
      if (!one.planes.empty()) {
        kind[static_cast<std::size_t>(i)] = kPlane;
        plane_slots[static_cast<std::size_t>(i)] = one.planes.front();
      } else if (!one.lines.empty()) {
        kind[static_cast<std::size_t>(i)] = kLine;
        lines[static_cast<std::size_t>(i)] = one.lines.front();
      }
    }
  };
  if (pool) {
    pool->Run(n, match);
  } else {
    match(0, n);
  }
  for (int i = 0; i < n; ++i) {
    if (kind[static_cast<std::size_t>(i)] == kPlane) problem->planes.push_back(plane_slots[static_cast<std::size_t>(i)]);
    if (kind[static_cast<std::size_t>(i)] == kLine) problem->lines.push_back(lines[static_cast<std::size_t>(i)]);
  }
}

}  // namespace bipednav::odometry
