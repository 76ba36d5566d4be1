#include "nav/odometry/correspondences.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>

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

void RingIndexedCloud::Build(FeatureCloud cloud, int num_rings) {
  all.cloud = std::move(cloud);
  all.Build();
  rings.assign(static_cast<std::size_t>(std::max(num_rings, 1)), {});
  for (std::size_t i = 0; i < all.cloud.size(); ++i) {
    const std::size_t r = all.cloud[i].ring;
    if (r >= rings.size()) rings.resize(r + 1);
    const Eigen::Vector3f& p = all.cloud[i].position;
    rings[r].emplace_back(std::atan2(p.y(), p.x()), static_cast<int>(i));
  }
  for (auto& ring : rings) std::sort(ring.begin(), ring.end());
}

int RingIndexedCloud::NearestInRing(int ring, const Eigen::Vector3f& q, int exclude, float max_d2, float* d2) const {
  if (ring < 0 || ring >= static_cast<int>(rings.size()) || rings[static_cast<std::size_t>(ring)].empty()) return -1;
  const auto& line = rings[static_cast<std::size_t>(ring)];
  const float horizontal = std::max(std::hypot(q.x(), q.y()), 0.3f);
  // A point within sqrt(max_d2) of q at horizontal range >= horizontal/2 lies within this
  // azimuth half-window of q.
  const float az = std::atan2(q.y(), q.x());
  const int n = static_cast<int>(line.size());
  const int start = static_cast<int>(std::lower_bound(line.begin(), line.end(), std::make_pair(az, -1)) - line.begin());
  int best = -1;
  float best_d2 = max_d2;
  // The window shrinks with the best distance found so far.
  float window = std::min(static_cast<float>(M_PI), 2.0f * std::sqrt(best_d2) / horizontal);
  for (const int dir : {1, -1}) {
    for (int step = (dir == 1 ? 0 : 1); step < n; ++step) {
      const int k = ((start + dir * step) % n + n) % n;
      float daz = std::fabs(line[static_cast<std::size_t>(k)].first - az);
      daz = std::min(daz, 2.0f * static_cast<float>(M_PI) - daz);
      if (daz > window) break;
      const int g = line[static_cast<std::size_t>(k)].second;
      if (g == exclude) continue;
      const float dd = (all.cloud[static_cast<std::size_t>(g)].position - q).squaredNorm();
      if (dd < best_d2) {
        best_d2 = dd;
        best = g;
        window = std::min(static_cast<float>(M_PI), 2.0f * std::sqrt(best_d2) / horizontal);
      }
    }
  }
  if (best >= 0) *d2 = best_d2;
  return best;
}

namespace {

// Nearest point on a ring within max_offset of `ring` (excluding `ring` itself).
int NearestInNearbyRings(const RingIndexedCloud& c, int ring, int max_offset, const Eigen::Vector3f& q,
                         float max_d2) {
  int best = -1;
  float best_d2 = max_d2;
  for (int off = -max_offset; off <= max_offset; ++off) {
    if (off == 0) continue;
    float d2 = 0.0f;
    const int g = c.NearestInRing(ring + off, q, -1, best_d2, &d2);
    if (g >= 0 && d2 <= best_d2) {
      best = g;
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace

void FindScanToScan(const FeatureCloud& sharp, const FeatureCloud& flat, const RingIndexedCloud& prev_edges,
                    const RingIndexedCloud& prev_planes, const Eigen::Isometry3d& estimate,
                    const CorrespondenceConfig& config, RegistrationProblem* problem) {
  const Anchor anchor(estimate);
  const float max_d2 = static_cast<float>(config.max_distance * config.max_distance);
  const float sup_d2 = static_cast<float>(config.max_support_distance * config.max_support_distance);
  std::vector<int> idx;
  std::vector<float> d2;
  for (const FeaturePoint& f : sharp) {
    const Eigen::Vector3f q = anchor.ToTarget(f.position);
    if (prev_edges.all.index.Knn(q, 1, &idx, &d2) < 1 || d2[0] > max_d2) continue;
    const int j = idx[0];
    const int ring_j = prev_edges.all.cloud[static_cast<std::size_t>(j)].ring;
    const int l = NearestInNearbyRings(prev_edges, ring_j, config.max_ring_offset, q, sup_d2);
    if (l < 0) continue;
    const Eigen::Vector3d a = Pos(prev_edges.all.cloud, j);
    const Eigen::Vector3d dir = Pos(prev_edges.all.cloud, l) - a;
    if (dir.norm() < 1e-3) continue;
    anchor.AddLine(f.position, a, dir.normalized(), problem);
  }
  for (const FeaturePoint& f : flat) {
    const Eigen::Vector3f q = anchor.ToTarget(f.position);
    if (prev_planes.all.index.Knn(q, 1, &idx, &d2) < 1 || d2[0] > max_d2) continue;
    const int j = idx[0];
    const int ring_j = prev_planes.all.cloud[static_cast<std::size_t>(j)].ring;
    float dl = 0.0f;
    const int l = prev_planes.NearestInRing(ring_j, q, j, sup_d2, &dl);
    if (l < 0 || dl > sup_d2) continue;
    const int m = NearestInNearbyRings(prev_planes, ring_j, config.max_ring_offset, q, sup_d2);
    if (m < 0) continue;
    const Eigen::Vector3d pj = Pos(prev_planes.all.cloud, j);
    const Eigen::Vector3d e1 = Pos(prev_planes.all.cloud, l) - pj, e2 = Pos(prev_planes.all.cloud, m) - pj;
    const Eigen::Vector3d n = e1.cross(e2);
    if (n.norm() < 0.1 * e1.norm() * e2.norm()) continue;  // nearly collinear (< ~6 deg)
    const Eigen::Vector3d nu = n.normalized();
    anchor.AddPlane(f.position, nu, -nu.dot(pj), problem);
  }
}

void FindScanToMap(const FeatureCloud& edges, const FeatureCloud& planes, const IndexedCloud& map_edges,
                   const IndexedCloud& map_planes, const Eigen::Isometry3d& estimate,
                   const CorrespondenceConfig& config, RegistrationProblem* problem) {
  const Anchor anchor(estimate);
  const float max_d2 = static_cast<float>(config.max_distance * config.max_distance);
  const int k = config.knn;
  std::vector<int> idx;
  std::vector<float> d2;
  auto moments = [&](const IndexedCloud& cloud, Eigen::Vector3d* mean, Eigen::Matrix3d* cov) {
    mean->setZero();
    for (int i : idx) *mean += Pos(cloud.cloud, i);
    *mean /= static_cast<double>(idx.size());
    cov->setZero();
    for (int i : idx) {
      const Eigen::Vector3d d = Pos(cloud.cloud, i) - *mean;
      *cov += d * d.transpose();
    }
    *cov /= static_cast<double>(idx.size());
  };
  Eigen::Vector3d mean;
  Eigen::Matrix3d cov;
  for (const FeaturePoint& f : edges) {
    if (map_edges.index.Knn(anchor.ToTarget(f.position), k, &idx, &d2) < k || d2.back() > max_d2) continue;
    moments(map_edges, &mean, &cov);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    if (eig.eigenvalues()(2) < config.line_eigen_ratio * eig.eigenvalues()(1)) continue;
    anchor.AddLine(f.position, mean, eig.eigenvectors().col(2), problem);
  }
  const double spread2 = config.min_plane_spread * config.min_plane_spread;
  for (const FeaturePoint& f : planes) {
    if (map_planes.index.Knn(anchor.ToTarget(f.position), k, &idx, &d2) < k || d2.back() > max_d2) continue;
    moments(map_planes, &mean, &cov);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    if (eig.eigenvalues()(1) < spread2) continue;
    const Eigen::Vector3d n = eig.eigenvectors().col(0);
    const double d = -n.dot(mean);
    bool ok = true;
    for (int i : idx) ok = ok && std::abs(n.dot(Pos(map_planes.cloud, i)) + d) <= config.plane_fit_tolerance;
    if (ok) anchor.AddPlane(f.position, n, d, problem);
  }
}

}  // namespace bipednav::odometry
