// Velocities of one band segment k (pose k → pose k+1 in ΔT_k) and their gradients with respect
// to the segment's variable block b[4k … 4k+6] = [x_k, y_k, β_k, ΔT_k, x_{k+1}, y_{k+1}, β_{k+1}]
// (see band.hpp). Shared by the velocity and acceleration cost terms.
//  Differential drive (paper): v = γ(d·h_k) ‖d‖ / ΔT_k with d = p_{k+1} − p_k, h_k = (cos β_k,
//    sin β_k) and the smooth sign γ(u) = g u / (1 + |g u|); vy = 0.
//  Omnidirectional: (vx, vy) = R(β_k)ᵀ d / ΔT_k (body frame of pose k).
//  Both: ω = wrap(β_{k+1} − β_k) / ΔT_k.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/teb_config.hpp"

namespace bipednav::planning {

using Grad7 = Eigen::Matrix<double, 7, 1>;

struct SegmentVelocity {
  double vx = 0.0, vy = 0.0, w = 0.0;  // m/s, m/s, rad/s (body frame of pose k)
  Grad7 dvx = Grad7::Zero(), dvy = Grad7::Zero(), dw = Grad7::Zero();
};

SegmentVelocity ComputeSegmentVelocity(const Band& band, int k, DriveMode mode, double gain);

/// Per-evaluation cache shared by the terms: cos β_k, sin β_k of every pose and the velocities of
/// every segment (computed once per objective evaluation instead of once per term).
struct BandKinematics {
  DriveMode mode = DriveMode::kDifferential;
  double sigmoid_gain = 100.0;
  std::vector<double> cos, sin;        // per pose
  std::vector<SegmentVelocity> seg;    // per segment

  void Compute(const Band& band);
};

/// The smooth sign γ(u) = g u / (1 + |g u|) and its derivative dγ/du.
inline double SmoothSign(double u, double gain, double* derivative) {
  const double gu = gain * u;
  const double den = 1.0 + (gu < 0.0 ? -gu : gu);
  if (derivative) *derivative = gain / (den * den);
  return gu / den;
}

}  // namespace bipednav::planning
