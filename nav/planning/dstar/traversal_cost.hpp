// Traversal cost model of the global planner on an 8-connected CostGrid (nav/common/cost_grid.hpp).
//
// Cell factor F(c) for a cell cost c (costmap_2d values, nav/common/cost_values.hpp):
//   - untraversable (F = +inf) when c >= lethal_threshold, except c == kNoInformation (255) when
//     unknown_is_free (the paper's global map counts unexplored space as free, Sec. II);
//     with unknown_is_free == false, 255 is untraversable.
//   - otherwise F(c) = 1 + cost_travel_multiplier * min(c, 252) / 252   (255 counts as c = 0).
// Edge cost between 8-neighbours u and v (units: metres, weighted):
//   c(u, v) = resolution * L(u, v) * (F(u) + F(v)) / 2,   L = 1 (side) or sqrt(2) (diagonal).
// c(u, v) = +inf when u or v is untraversable, or, for a diagonal move, when either of the two
// side cells it passes between is untraversable (no corner cutting). The cost is symmetric.
// Heuristic: octile distance, h = D * (max - min) + D2 * min with D, D2 the costs of a side and a
// diagonal step of factor 1. Since F >= 1 it is admissible and consistent.
// Exactness: every edge cost (and D, D2) is rounded to a multiple of kCostQuantum = 2^-36 m, so
// all sums the search forms (g, rhs, keys, k_m) are exact in double precision while below 2^17 m.
// D* Lite's termination test compares keys whose first parts tie exactly in exact arithmetic
// (e.g. along an optimal path); with rounding those ties break randomly and the search can stop
// early with a wrong cost. The rounding changes a cost by at most 2^-37 m per edge.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "nav/common/cost_grid.hpp"
#include "nav/common/cost_values.hpp"
#include "nav/common/result.hpp"

namespace bipednav::planning {

constexpr double kInfCost = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kCostQuantum = 1.0 / 68719476736.0;  // 2^-36 m

/// Rounds a cost in [0, 2^15) m to the nearest multiple of kCostQuantum (inf stays inf). Adding
/// and subtracting 1.5 * 2^52 rounds to an integer in the default rounding mode (no libm call).
inline double QuantizeCost(double c) {
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52
  const double t = c * 68719476736.0 + kRound;  // IEEE: not folded without -ffast-math
  return (t - kRound) * kCostQuantum;
}

/// Edge cost from the two cell factors and half the step length (resolution * L / 2).
inline double StepCost(double half_step, double fu, double fv) { return QuantizeCost(half_step * (fu + fv)); }

/// The 8 neighbour offsets: 0..3 are the sides (+x, +y, -x, -y), 4..7 the diagonals.
constexpr std::array<int, 8> kNeighbourDi = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr std::array<int, 8> kNeighbourDj = {0, 1, 0, -1, 1, 1, -1, -1};

struct TraversalCostConfig {
  /// Cells with cost >= this are untraversable. Default 253: inscribed and lethal.
  std::uint8_t lethal_threshold = cost::kInscribed;
  /// Treat kNoInformation (255) as free space (the paper's global map does).
  bool unknown_is_free = true;
  /// Weight w of the inflation cost in F(c) = 1 + w * c / 252 (as Nav2 Smac 2D's
  /// cost_travel_multiplier). 0 = shortest geometric path among traversable cells.
  double cost_travel_multiplier = 2.0;
};

class TraversalCostModel {
 public:
  static Result<TraversalCostModel> Create(const TraversalCostConfig& config) {
    if (config.lethal_threshold == 0) return MakeError("lethal_threshold must be >= 1");
    if (!(config.cost_travel_multiplier >= 0.0) || !std::isfinite(config.cost_travel_multiplier)) {
      return MakeError("cost_travel_multiplier must be finite and >= 0");
    }
    return TraversalCostModel(config);
  }

  const TraversalCostConfig& config() const { return config_; }

  /// F(c) (see file comment); +inf when untraversable.
  double Factor(std::uint8_t c) const { return factor_[c]; }
  bool Traversable(std::uint8_t c) const { return factor_[c] != kInfCost; }

  /// c(u, u + kNeighbour[d]) on row-major `cells` of geometry `g`; +inf if blocked or off-grid.
  double EdgeCost(const std::uint8_t* cells, const GridGeometry& g, Cell u, int d) const {
    const Cell v{u.i + kNeighbourDi[d], u.j + kNeighbourDj[d]};
    if (!g.Contains(v)) return kInfCost;
    const double fu = factor_[cells[g.Index(u)]];
    const double fv = factor_[cells[g.Index(v)]];
    if (fu == kInfCost || fv == kInfCost) return kInfCost;
    if (d < 4) return StepCost(0.5 * g.resolution, fu, fv);
    if (!Traversable(cells[g.Index(Cell{v.i, u.j})]) || !Traversable(cells[g.Index(Cell{u.i, v.j})])) {
      return kInfCost;
    }
    return StepCost(0.5 * g.resolution * kSqrt2, fu, fv);
  }

  /// Octile distance between cells (metres, quantized steps; exact).
  static double Heuristic(Cell a, Cell b, double resolution) {
    const int di = std::abs(a.i - b.i);
    const int dj = std::abs(a.j - b.j);
    return Octile(di, dj, QuantizeCost(resolution), QuantizeCost(resolution * kSqrt2));
  }
  /// The same with the step costs precomputed: side = QuantizeCost(res), diag = QuantizeCost(res*sqrt2).
  static double Octile(int di, int dj, double side, double diag) {
    const int lo = std::min(di, dj);
    return side * (std::max(di, dj) - lo) + diag * lo;
  }

 private:
  explicit TraversalCostModel(const TraversalCostConfig& config) : config_(config) {
    for (int c = 0; c < 256; ++c) {
      const bool unknown = c == cost::kNoInformation;
      const bool blocked = unknown ? !config.unknown_is_free : c >= config.lethal_threshold;
      const double scaled = unknown ? 0.0 : std::min(c, 252) / 252.0;
      factor_[static_cast<std::size_t>(c)] = blocked ? kInfCost : 1.0 + config.cost_travel_multiplier * scaled;
    }
  }

  TraversalCostConfig config_;
  std::array<double, 256> factor_{};
};

}  // namespace bipednav::planning
