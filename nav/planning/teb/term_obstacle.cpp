#include "nav/planning/teb/term_obstacle.hpp"

#include <algorithm>
#include <cmath>

#include "nav/planning/teb/penalty.hpp"

namespace bipednav::planning {

namespace {

// Closest point parameter u* ∈ [0, 1] of segment a–b to c.
double ClosestU(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 < 1e-18) return 0.0;
  return std::clamp((c - a).dot(d) / len2, 0.0, 1.0);
}

}  // namespace

std::vector<SegmentObstaclePair> AttachObstacles(const Band& band, const ObstacleList& obstacles,
                                                 double reach, int max_per_segment) {
  std::vector<SegmentObstaclePair> pairs;
  struct Near { double d; std::size_t i; };
  std::vector<Near> near;
  for (int k = 0; k + 1 < band.NumPoses(); ++k) {
    const Eigen::Vector2d a = band.Position(k), b = band.Position(k + 1);
    const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    near.clear();
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const TebObstacle& o = obstacles[i];
      if (o.IsDynamic()) continue;
      // Outside the segment's box grown by reach + r, the surface is farther than reach.
      const double grow = reach + o.radius;
      if (o.position.x() < lo.x() - grow || o.position.x() > hi.x() + grow || o.position.y() < lo.y() - grow ||
          o.position.y() > hi.y() + grow) {
        continue;
      }
      const double d = SegmentSurfaceDistance(a, b, o.position, o.radius, nullptr, nullptr);
      if (d < reach) near.push_back({d, i});
    }
    const auto cmp = [](const Near& x, const Near& y) { return x.d < y.d || (x.d == y.d && x.i < y.i); };
    const std::size_t keep = std::min(near.size(), static_cast<std::size_t>(std::max(max_per_segment, 0)));
    std::partial_sort(near.begin(), near.begin() + static_cast<long>(keep), near.end(), cmp);
    for (std::size_t j = 0; j < keep; ++j) {
      const TebObstacle& o = obstacles[near[j].i];
      pairs.push_back({k, o.position, o.radius});
    }
  }
  return pairs;
}

double SegmentSurfaceDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const Eigen::Vector2d& c, double r, Eigen::Vector2d* dd_da,
                              Eigen::Vector2d* dd_db) {
  const double u = ClosestU(a, b, c);
  Eigen::Vector2d n;
  const double d = SurfaceDistance(a + u * (b - a), c, r, &n);
  if (dd_da) *dd_da = (1.0 - u) * n;
  if (dd_db) *dd_db = u * n;
  return d;
}

double SurfaceDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double r,
                       Eigen::Vector2d* dd_dp) {
  const Eigen::Vector2d d = p - c;
  const double n = d.norm();
  if (dd_dp) *dd_dp = n > 1e-12 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::Zero();
  return n - r;
}

double ObstacleTerm::Evaluate(const Band& band, const BandKinematics& /*kin*/, Eigen::VectorXd* grad) const {
  // Both residuals vanish beyond this surface distance.
  const double reach = std::max(weight > 0.0 ? min_obstacle_dist + epsilon : 0.0,
                                weight_inflation > 0.0 ? inflation_dist : 0.0);
  double f = 0.0;
  for (const SegmentObstaclePair& pr : pairs) {
    const Eigen::Vector2d a = band.Position(pr.segment), b = band.Position(pr.segment + 1);
    const double lim = reach + pr.radius;  // both ends and the centre beyond: no penalty
    const double u = ClosestU(a, b, pr.center);
    const Eigen::Vector2d diff = a + u * (b - a) - pr.center;
    const double n2 = diff.squaredNorm();
    if (n2 >= lim * lim) continue;
    const double n = std::sqrt(n2);
    const double d = n - pr.radius;
    const Penalty hard = weight > 0.0 ? PenaltyBelow(d, min_obstacle_dist, epsilon) : Penalty{};
    const Penalty soft = weight_inflation > 0.0 ? PenaltyBelow(d, inflation_dist, 0.0) : Penalty{};
    if (hard.e == 0.0 && soft.e == 0.0) continue;
    f += weight * hard.e * hard.e + weight_inflation * soft.e * soft.e;
    if (!grad) continue;
    const double g = 2.0 * (weight * hard.e * hard.de + weight_inflation * soft.e * soft.de);
    const Eigen::Vector2d unit = n > 1e-12 ? Eigen::Vector2d(diff / n) : Eigen::Vector2d::Zero();
    grad->segment<2>(4 * pr.segment) += g * (1.0 - u) * unit;
    grad->segment<2>(4 * pr.segment + 4) += g * u * unit;
  }
  return f;
}

}  // namespace bipednav::planning
