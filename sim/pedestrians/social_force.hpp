// The Helbing–Molnár social-force model (D. Helbing, P. Molnár, "Social force model for
// pedestrian dynamics", Phys. Rev. E 51, 4282, 1995), as forces per unit mass (m/s²) on a
// pedestrian α. World frame, metres, seconds.
//   driving:     f⁰ = (v⁰ e − v) / τ                                   (eq. 2)
//   pedestrians: f_αβ = −∇_r V(b),  V(b) = V⁰ exp(−b / σ),  r = r_α − r_β,       (eq. 3–4)
//                2b = √((|r| + |r − y|)² − |y|²),  y = v_β Δt (β's step)
//                ∇_r b = (|r| + |r − y|) / (4b) · (r/|r| + (r − y)/|r − y|)
//   boundaries:  f_αB = −∇ U(|r_αB|),  U = U⁰ exp(−|r_αB| / R),  r_αB = r_α − (nearest point of B)
//                = (U⁰ / R) exp(−|r_αB| / R) r_αB / |r_αB|                  (eq. 5)
//   perception:  w(e, f) = 1 if e · (−f) ≥ |f| cos φ, else c                  (eq. 8)
// Bodies: the paper's pedestrians are points; ours have radii, so distances are measured from
// contact (as in Helbing, Farkas & Vicsek 2000): V uses b − ρ with ρ = r_α + r_β, and U uses
// |r_αB| − r_α. With ρ = 0 the formulas are the paper's.
// with the paper's V⁰ = 2.1 m²/s², σ = 0.3 m, Δt = 2 s, U⁰ = 10 m²/s², R = 0.2 m, 2φ = 200°,
// c = 0.5 and v_max = 1.3 v⁰ (eq. 11).
#pragma once

#include <Eigen/Core>

namespace bipednav::sim {

struct SocialForceParams {
  double interaction_strength = 2.1;  // V⁰, m²/s²
  double interaction_range = 0.3;     // σ, m
  double step_time = 2.0;             // Δt, s
  double boundary_strength = 10.0;    // U⁰, m²/s²
  double boundary_range = 0.2;        // R, m
  double view_half_angle = 100.0 * 3.14159265358979323846 / 180.0;  // φ, rad
  double out_of_view_weight = 0.5;    // c
  double max_speed_factor = 1.3;      // v_max / v⁰
};

/// b of the elliptical potential for r = r_α − r_β and β's step y = v_β Δt (m).
double EllipseSemiMinorAxis(const Eigen::Vector2d& r, const Eigen::Vector2d& y);
/// V = V⁰ exp(−(b − ρ)/σ) (m²/s²); ρ = sum of the two body radii (m).
double PedestrianPotential(const Eigen::Vector2d& r, const Eigen::Vector2d& y, double rho, const SocialForceParams& p);
/// f_αβ = −∇_r V (m/s²), analytic.
Eigen::Vector2d PedestrianRepulsion(const Eigen::Vector2d& r, const Eigen::Vector2d& y, double rho,
                                    const SocialForceParams& p);
/// f_αB for r_αB = r_α − nearest boundary point and α's body radius (m/s²).
Eigen::Vector2d BoundaryRepulsion(const Eigen::Vector2d& r_ab, double radius, const SocialForceParams& p);
/// w(e, f): 1 when the source of force f lies within the view cone around the desired direction e.
double PerceptionWeight(const Eigen::Vector2d& e, const Eigen::Vector2d& f, const SocialForceParams& p);
/// f⁰ = (v⁰ e − v) / τ.
Eigen::Vector2d DrivingForce(const Eigen::Vector2d& v, const Eigen::Vector2d& e, double desired_speed, double tau);

}  // namespace bipednav::sim
