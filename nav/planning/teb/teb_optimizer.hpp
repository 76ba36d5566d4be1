// Solves the TEB problem (teb_problem.hpp) with NLopt's LD_LBFGS on the analytic gradient.
// Outer loop (no_outer_iterations): resize the band (AutoResize), re-attach obstacles and
// via-points, then at most no_inner_iterations objective+gradient evaluations of L-BFGS over the
// free block b[3 … 4n−5] (interior poses and every ΔT, with ΔT >= dt_min as a bound; the first
// and last poses stay fixed). Deterministic: same inputs, same band, bit for bit.
#pragma once

#include "nav/planning/teb/band.hpp"
#include "nav/planning/teb/teb_config.hpp"
#include "nav/planning/teb/teb_problem.hpp"

namespace bipednav::planning {

struct OptimizeStats {
  int evaluations = 0;  // objective evaluations over all outer iterations
  double cost = 0.0;    // f(b) of the final band with terms attached to it
};

OptimizeStats OptimizeBand(Band& band, const ProblemInputs& in, const TebConfig& config);

}  // namespace bipednav::planning
