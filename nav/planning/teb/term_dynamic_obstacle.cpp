#include "nav/planning/teb/term_dynamic_obstacle.hpp"

#include "nav/planning/teb/penalty.hpp"
#include "nav/planning/teb/term_obstacle.hpp"

namespace bipednav::planning {

double DynamicObstacleTerm::Evaluate(const Band& band, const BandKinematics& /*kin*/, Eigen::VectorXd* grad) const {
  double f = 0.0;
  for (const TebObstacle& o : obstacles) {
    double t = band.Dt(0);
    for (int k = 1; k + 1 < band.NumPoses(); ++k) {
      Eigen::Vector2d dd;
      const double d = SurfaceDistance(band.Position(k), o.PositionAt(t), o.radius, &dd);
      const Penalty pm = PenaltyBelow(d, min_obstacle_dist, epsilon);
      const Penalty pi = PenaltyBelow(d, inflation_dist, 0.0);
      const double ge = 2.0 * (weight * pm.e * pm.de + weight_inflation * pi.e * pi.de);
      f += weight * pm.e * pm.e + weight_inflation * pi.e * pi.e;
      if (grad && ge != 0.0) {
        grad->segment<2>(4 * k) += ge * dd;
        const double dt_grad = ge * -dd.dot(o.velocity);  // ∂d/∂t_k = −n·v, ∂t_k/∂ΔT_i = 1
        for (int i = 0; i < k; ++i) (*grad)[4 * i + 3] += dt_grad;
      }
      t += band.Dt(k);
    }
  }
  return f;
}

}  // namespace bipednav::planning
