#include "nav/planning/teb/segment_kinematics.hpp"

#include <cmath>

#include "nav/common/pose2d.hpp"

namespace bipednav::planning {

// Local block order: 0 x_k, 1 y_k, 2 β_k, 3 ΔT_k, 4 x_{k+1}, 5 y_{k+1}, 6 β_{k+1}.
namespace {

SegmentVelocity Velocity(const Band& band, int k, DriveMode mode, double gain, double c, double sn) {
  SegmentVelocity s;
  const double dx = band.X(k + 1) - band.X(k);
  const double dy = band.Y(k + 1) - band.Y(k);
  const double dt = band.Dt(k);
  const double fwd = dx * c + dy * sn;   // d · h_k
  const double lat = -dx * sn + dy * c;  // d · h_k⊥
  if (mode == DriveMode::kDifferential) {
    const double dist = std::sqrt(dx * dx + dy * dy);
    double dgamma = 0.0;
    const double gamma = SmoothSign(fwd, gain, &dgamma);
    s.vx = gamma * dist / dt;
    // ∂v/∂(dx, dy) = (γ' h ‖d‖ + γ d/‖d‖) / ΔT;  ∂v/∂β_k = γ' lat ‖d‖ / ΔT.
    const double ux = dist > 1e-12 ? dx / dist : 0.0;
    const double uy = dist > 1e-12 ? dy / dist : 0.0;
    const double gx = (dgamma * c * dist + gamma * ux) / dt;
    const double gy = (dgamma * sn * dist + gamma * uy) / dt;
    s.dvx << -gx, -gy, dgamma * lat * dist / dt, -s.vx / dt, gx, gy, 0.0;
  } else {
    s.vx = fwd / dt;
    s.vy = lat / dt;
    s.dvx << -c / dt, -sn / dt, lat / dt, -s.vx / dt, c / dt, sn / dt, 0.0;
    s.dvy << sn / dt, -c / dt, -fwd / dt, -s.vy / dt, -sn / dt, c / dt, 0.0;
  }
  const double dth = AngleDiff(band.Theta(k + 1), band.Theta(k));
  s.w = dth / dt;
  s.dw << 0.0, 0.0, -1.0 / dt, -s.w / dt, 0.0, 0.0, 1.0 / dt;
  return s;
}

}  // namespace

SegmentVelocity ComputeSegmentVelocity(const Band& band, int k, DriveMode mode, double gain) {
  return Velocity(band, k, mode, gain, std::cos(band.Theta(k)), std::sin(band.Theta(k)));
}

void BandKinematics::Compute(const Band& band) {
  const int n = band.NumPoses();
  cos.resize(static_cast<std::size_t>(n));
  sin.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    cos[k] = std::cos(band.Theta(k));
    sin[k] = std::sin(band.Theta(k));
  }
  seg.resize(static_cast<std::size_t>(n - 1));
  for (int k = 0; k + 1 < n; ++k) seg[k] = Velocity(band, k, mode, sigmoid_gain, cos[k], sin[k]);
}

}  // namespace bipednav::planning
