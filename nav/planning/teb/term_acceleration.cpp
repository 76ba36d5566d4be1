#include "nav/planning/teb/term_acceleration.hpp"

#include <vector>

#include "nav/planning/teb/penalty.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"

namespace bipednav::planning {

AccelerationTerm AccelerationTerm::FromConfig(const TebConfig& c, const Twist2D& start_velocity,
                                              bool constrain_goal) {
  AccelerationTerm t;
  t.weight_x = c.weight_acc_lim_x;
  t.weight_y = c.weight_acc_lim_y;
  t.weight_theta = c.weight_acc_lim_theta;
  t.acc_lim_x = c.acc_lim_x;
  t.acc_lim_y = c.acc_lim_y;
  t.acc_lim_theta = c.acc_lim_theta;
  t.epsilon = c.penalty_epsilon;
  t.start_velocity = start_velocity;
  t.constrain_goal = constrain_goal;
  return t;
}

namespace {

struct Component {
  double weight, limit;
  double SegmentVelocity::*v;
  Grad7 SegmentVelocity::*dv;
};

}  // namespace

double AccelerationTerm::Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const {
  const int m = band.NumSegments();
  const std::vector<SegmentVelocity>& seg = kin.seg;
  const Component comps[3] = {{weight_x, acc_lim_x, &SegmentVelocity::vx, &SegmentVelocity::dvx},
                              {weight_theta, acc_lim_theta, &SegmentVelocity::w, &SegmentVelocity::dw},
                              {weight_y, acc_lim_y, &SegmentVelocity::vy, &SegmentVelocity::dvy}};
  const std::size_t num_comps = kin.mode == DriveMode::kOmnidirectional ? 3 : 2;
  const double start_v[3] = {start_velocity.vx, start_velocity.wz, start_velocity.vy};
  const double goal_v[3] = {goal_velocity.vx, goal_velocity.wz, goal_velocity.vy};
  double f = 0.0;
  for (std::size_t ci = 0; ci < num_comps; ++ci) {
    const Component& c = comps[ci];
    if (c.weight == 0.0) continue;
    // Interior: a = 2 (v1 − v0) / (ΔT_k + ΔT_{k+1}).
    for (int k = 0; k + 1 < m; ++k) {
      const double v0 = seg[k].*c.v, v1 = seg[k + 1].*c.v;
      const double tsum = band.Dt(k) + band.Dt(k + 1);
      const double a = 2.0 * (v1 - v0) / tsum;
      const Penalty p = PenaltyInterval(a, -c.limit, c.limit, epsilon);
      if (p.e == 0.0) continue;
      f += c.weight * p.e * p.e;
      if (!grad) continue;
      const double g = 2.0 * c.weight * p.e * p.de;
      grad->segment<7>(4 * k) += (g * -2.0 / tsum) * (seg[k].*c.dv);
      grad->segment<7>(4 * k + 4) += (g * 2.0 / tsum) * (seg[k + 1].*c.dv);
      (*grad)[4 * k + 3] += g * -a / tsum;
      (*grad)[4 * k + 7] += g * -a / tsum;
    }
    // Start: a = (v_0 − v_start) / ΔT_0; goal: a = (v_goal − v_last) / ΔT_last.
    for (int end = 0; end < 2; ++end) {
      if (end == 1 && !constrain_goal) continue;
      const int k = end == 0 ? 0 : m - 1;
      const double dt = band.Dt(k);
      const double vk = seg[k].*c.v;
      const double sign = end == 0 ? 1.0 : -1.0;
      const double a = end == 0 ? (vk - start_v[ci]) / dt : (goal_v[ci] - vk) / dt;
      const Penalty p = PenaltyInterval(a, -c.limit, c.limit, epsilon);
      if (p.e == 0.0) continue;
      f += c.weight * p.e * p.e;
      if (!grad) continue;
      const double g = 2.0 * c.weight * p.e * p.de;
      grad->segment<7>(4 * k) += (g * sign / dt) * (seg[k].*c.dv);
      (*grad)[4 * k + 3] += g * -a / dt;
    }
  }
  return f;
}

}  // namespace bipednav::planning
