// Penalty functions φ/χ of Rösmann et al. (teb_local_planner's penaltyBoundToInterval /
// penaltyBoundFromBelow): the residual e >= 0 by which a quantity violates its bound tightened
// by ε; the cost term then adds weight * e² (a quadratic penalty, C¹ in the quantity).
#pragma once

namespace bipednav::planning {

struct Penalty {
  double e = 0.0;   // violation beyond the ε-tightened bound, >= 0
  double de = 0.0;  // d e / d var (−1, 0 or +1)
};

/// var should lie in [lo + eps, hi − eps].
inline Penalty PenaltyInterval(double var, double lo, double hi, double eps) {
  if (var < lo + eps) return {lo + eps - var, -1.0};
  if (var > hi - eps) return {var - (hi - eps), 1.0};
  return {};
}

/// var should be >= lo + eps.
inline Penalty PenaltyBelow(double var, double lo, double eps) {
  if (var < lo + eps) return {lo + eps - var, -1.0};
  return {};
}

}  // namespace bipednav::planning
