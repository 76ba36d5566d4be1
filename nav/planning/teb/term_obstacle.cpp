#include "nav/planning/teb/term_obstacle.hpp"

#include "nav/planning/teb/penalty.hpp"

namespace bipednav::planning {

std::vector<PoseObstaclePair> AttachObstacles(const Band& band, const ObstacleList& obstacles,
                                              double reach) {
  std::vector<PoseObstaclePair> pairs;
  for (int k = 1; k + 1 < band.NumPoses(); ++k) {
    const Eigen::Vector2d p = band.Position(k);
    for (const Obstacle& o : obstacles) {
      if (o.IsDynamic()) continue;
      const double lim = reach + o.radius;
      if ((p - o.position).squaredNorm() < lim * lim) pairs.push_back({k, o.position, o.radius});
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
