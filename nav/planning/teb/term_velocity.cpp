#include "nav/planning/teb/term_velocity.hpp"

#include "nav/planning/teb/penalty.hpp"
#include "nav/planning/teb/segment_kinematics.hpp"

namespace bipednav::planning {

VelocityTerm VelocityTerm::FromConfig(const TebConfig& c) {
  VelocityTerm t;
  t.weight_x = c.weight_max_vel_x;
  t.weight_y = c.weight_max_vel_y;
  t.weight_theta = c.weight_max_vel_theta;
  t.max_vel_x = c.max_vel_x;
  t.max_vel_x_backwards = c.max_vel_x_backwards;
  t.max_vel_y = c.max_vel_y;
  t.max_vel_theta = c.max_vel_theta;
  t.epsilon = c.penalty_epsilon;
  return t;
}

namespace {

// Adds w·φ(var)² and its gradient (through dvar, the segment block gradient) at block offset i.
double AddPenalty(double w, const Penalty& p, const Grad7& dvar, int i, Eigen::VectorXd* grad) {
  if (p.e == 0.0 || w == 0.0) return 0.0;
  if (grad) grad->segment<7>(i) += (2.0 * w * p.e * p.de) * dvar;
  return w * p.e * p.e;
}

}  // namespace

double VelocityTerm::Evaluate(const Band& band, const BandKinematics& kin, Eigen::VectorXd* grad) const {
  double f = 0.0;
  for (int k = 0; k < band.NumSegments(); ++k) {
    const SegmentVelocity& s = kin.seg[k];
    const int i = 4 * k;
    f += AddPenalty(weight_x, PenaltyInterval(s.vx, -max_vel_x_backwards, max_vel_x, epsilon), s.dvx,
                    i, grad);
    if (kin.mode == DriveMode::kOmnidirectional) {
      f += AddPenalty(weight_y, PenaltyInterval(s.vy, -max_vel_y, max_vel_y, epsilon), s.dvy, i,
                      grad);
    }
    f += AddPenalty(weight_theta, PenaltyInterval(s.w, -max_vel_theta, max_vel_theta, epsilon),
                    s.dw, i, grad);
  }
  return f;
}

}  // namespace bipednav::planning
