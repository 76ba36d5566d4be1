// Algebraic circle fit (Kåsa 1976): the circle (centre c, radius R) that minimises
// Σ (|p_i − c|² − R²)² over points p_i of the x-y plane. Writing |p|² = A x + B y + C, the fit is
// the linear least-squares solution of the normal equations
//   [Σxx Σxy Σx] [A]   [Σxw]
//   [Σxy Σyy Σy] [B] = [Σyw],   w = x² + y²,
//   [Σx  Σy  n ] [C]   [Σw ]
// with c = (A, B) / 2 and R² = C + |c|². Coordinates are taken relative to a reference point
// (the cluster's mean) so that the sums stay well conditioned far from the origin.
// Used by the moving-obstacle tracker: the centre of a person's or a post's visible arc is where
// the body is, whereas the arc's mean lies towards the sensor (by ~0.2 m for a 0.25 m
// cylinder) and the arc's extent about that mean overstates the radius.
// Units: metres; frame: whatever the points are given in (x-y).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace bipednav::perception {

struct Circle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m
  double radius = 0.0;                               // m
  double rms = 0.0;  // m, RMS of |p − c| − R over the points (first-order from the sums)
};

/// The sums of the normal equations above, accumulated point by point relative to `reference`.
class CircleMoments {
 public:
  explicit CircleMoments(const Eigen::Vector2d& reference) : reference_(reference) {}
  void Add(const Eigen::Vector2d& p);
  int count() const { return n_; }
  const Eigen::Vector2d& reference() const { return reference_; }

 private:
  friend std::optional<Circle> FitCircle(const CircleMoments& moments);
  Eigen::Vector2d reference_;
  int n_ = 0;
  double sx_ = 0, sy_ = 0, sxx_ = 0, sxy_ = 0, syy_ = 0, sxw_ = 0, syw_ = 0, sw_ = 0, sww_ = 0;
};

/// The fitted circle, or none for fewer than 3 points or (near-)collinear ones (the system's
/// determinant below 1e-12 of its scale).
std::optional<Circle> FitCircle(const CircleMoments& moments);

}  // namespace bipednav::perception
