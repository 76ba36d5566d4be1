#include "nav/planning/teb/term_obstacle.hpp"

#include "nav/planning/teb/penalty.hpp"

#include <algorithm>

namespace bipednav::planning {

std::vector<PoseObstaclePair> AttachObstacles(const Band& band, const ObstacleList& obstacles,
                                              double reach, int max_per_pose) {
  std::vector<PoseObstaclePair> pairs;
  struct Near { double d; std::size_t i; };
  std::vector<Near> near;
  for (int k = 1; k + 1 < band.NumPoses(); ++k) {
    const Eigen::Vector2d p = band.Position(k);
    near.clear();
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const Obstacle& o = obstacles[i];
      if (o.IsDynamic()) continue;
      const double d = (p - o.position).norm() - o.radius;
      if (d < reach) near.push_back({d, i});
    }
    const auto cmp = [](const Near& a, const Near& b) { return a.d < b.d || (a.d == b.d && a.i < b.i); };
    const std::size_t keep = std::min(near.size(), static_cast<std::size_t>(std::max(max_per_pose, 0)));
    std::partial_sort(near.begin(), near.begin() + static_cast<long>(keep), near.end(), cmp);
    for (std::size_t j = 0; j < keep; ++j) {
      const Obstacle& o = obstacles[near[j].i];
      pairs.push_back({k, o.position, o.radius});
    }
  }
  return pairs;
}

double SurfaceDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double r,
                       Eigen::Vector2d* dd_dp) {
  const Eigen::Vector2d d = p - c;
  const double n = d.norm();
  if (dd_dp) *dd_dp = n > 1e-12 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::Zero();
  return n - r;
}

double ObstacleTerm::Evaluate(const Band& band, const BandKinematics& /*kin*/, Eigen::VectorXd* grad) const {
  double f = 0.0;
  for (const PoseObstaclePair& pr : pairs) {
    const double lim = min_obstacle_dist + epsilon + pr.radius;  // no penalty beyond: skip sqrt
    if ((band.Position(pr.pose) - pr.center).squaredNorm() >= lim * lim) continue;
    Eigen::Vector2d dd;
    const double d = SurfaceDistance(band.Position(pr.pose), pr.center, pr.radius, &dd);
    const Penalty p = PenaltyBelow(d, min_obstacle_dist, epsilon);
    if (p.e == 0.0) continue;
    f += weight * p.e * p.e;
    if (grad) grad->segment<2>(4 * pr.pose) += (2.0 * weight * p.e * p.de) * dd;
  }
  return f;
}

}  // namespace bipednav::planning
