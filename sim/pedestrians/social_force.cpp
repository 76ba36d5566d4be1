#include "sim/pedestrians/social_force.hpp"

#include <cmath>

namespace bipednav::sim {
namespace {
constexpr double kTiny = 1e-9;
}  // namespace

double EllipseSemiMinorAxis(const Eigen::Vector2d& r, const Eigen::Vector2d& y) {
  const double s = r.norm() + (r - y).norm();
  return 0.5 * std::sqrt(std::max(0.0, s * s - y.squaredNorm()));
}

double PedestrianPotential(const Eigen::Vector2d& r, const Eigen::Vector2d& y, double rho, const SocialForceParams& p) {
  return p.interaction_strength * std::exp(-(EllipseSemiMinorAxis(r, y) - rho) / p.interaction_range);
}

Eigen::Vector2d PedestrianRepulsion(const Eigen::Vector2d& r, const Eigen::Vector2d& y, double rho,
                                    const SocialForceParams& p) {
  const double nr = r.norm(), nry = (r - y).norm();
  const double b = EllipseSemiMinorAxis(r, y);
  if (nr < kTiny || nry < kTiny || b < kTiny) return Eigen::Vector2d::Zero();  // degenerate: no direction
  const Eigen::Vector2d grad_b = (nr + nry) / (4.0 * b) * (r / nr + (r - y) / nry);
  // −dV/db = (V⁰/σ) exp(−(b − ρ)/σ)
  return p.interaction_strength / p.interaction_range * std::exp(-(b - rho) / p.interaction_range) * grad_b;
}

Eigen::Vector2d BoundaryRepulsion(const Eigen::Vector2d& r_ab, double radius, const SocialForceParams& p) {
  const double d = r_ab.norm();
  if (d < kTiny) return Eigen::Vector2d::Zero();
  return p.boundary_strength / p.boundary_range * std::exp(-(d - radius) / p.boundary_range) * (r_ab / d);
}

double PerceptionWeight(const Eigen::Vector2d& e, const Eigen::Vector2d& f, const SocialForceParams& p) {
  return e.dot(-f) >= f.norm() * std::cos(p.view_half_angle) ? 1.0 : p.out_of_view_weight;
}

Eigen::Vector2d DrivingForce(const Eigen::Vector2d& v, const Eigen::Vector2d& e, double desired_speed, double tau) {
  return (desired_speed * e - v) / tau;
}

}  // namespace bipednav::sim
