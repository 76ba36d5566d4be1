// Robust loss functions for iteratively re-weighted least squares. For a residual of norm s
// (m) and scale c (m): Huber rho = s^2/2 (s <= c), c (s - c/2) otherwise, weight min(1, c/s);
// Cauchy rho = c^2/2 log(1 + (s/c)^2), weight 1 / (1 + (s/c)^2). kNone: rho = s^2/2, weight 1.
// Points of moving obstacles produce large residuals and so get small weights.
#pragma once

#include <cmath>

namespace bipednav::odometry {

enum class RobustKernel { kNone, kHuber, kCauchy };

inline double RobustWeight(RobustKernel k, double s, double c) {
  switch (k) {
    case RobustKernel::kHuber: return s <= c ? 1.0 : c / s;
    case RobustKernel::kCauchy: return 1.0 / (1.0 + (s / c) * (s / c));
    case RobustKernel::kNone: break;
  }
  return 1.0;
}

inline double RobustCost(RobustKernel k, double s, double c) {
  switch (k) {
    case RobustKernel::kHuber: return s <= c ? 0.5 * s * s : c * (s - 0.5 * c);
    case RobustKernel::kCauchy: return 0.5 * c * c * std::log1p((s / c) * (s / c));
    case RobustKernel::kNone: break;
  }
  return 0.5 * s * s;
}

}  // namespace bipednav::odometry
