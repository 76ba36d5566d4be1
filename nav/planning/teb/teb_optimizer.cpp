#include "nav/planning/teb/teb_optimizer.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace bipednav::planning {

namespace {

struct Context {
  Band* band;
  const TebProblem* problem;
  Eigen::VectorXd grad;
  int evaluations = 0;
};

constexpr int kFirstFree = 3;

double Objective(unsigned n, const double* x, double* g, void* data) {
  Context& ctx = *static_cast<Context*>(data);
  Eigen::VectorXd& b = ctx.band->b;
  for (unsigned i = 0; i < n; ++i) b[kFirstFree + static_cast<int>(i)] = x[i];
  ++ctx.evaluations;
  const double f = ctx.problem->Evaluate(*ctx.band, g ? &ctx.grad : nullptr);
  if (g) {
    for (unsigned i = 0; i < n; ++i) g[i] = ctx.grad[kFirstFree + static_cast<int>(i)];
  }
  return f;
}

}  // namespace

OptimizeStats OptimizeBand(Band& band, const ProblemInputs& in, const TebConfig& c) {
  OptimizeStats stats;
  for (int outer = 0; outer < c.no_outer_iterations; ++outer) {
    AutoResize(band, c);
    const TebProblem problem = BuildProblem(band, in, c);
    const int nfree = static_cast<int>(band.b.size()) - 2 * kFirstFree;
    std::vector<double> x(band.b.data() + kFirstFree, band.b.data() + kFirstFree + nfree);
    std::vector<double> lb(static_cast<std::size_t>(nfree), -HUGE_VAL);
    for (int i = 0; i < nfree; i += 4) lb[static_cast<std::size_t>(i)] = c.dt_min;  // ΔT slots
    for (int i = 0; i < nfree; i += 4) x[static_cast<std::size_t>(i)] = std::max(x[i], c.dt_min);
    Context ctx{&band, &problem, Eigen::VectorXd(), 0};
    nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(nfree));
    opt.set_lower_bounds(lb);
    opt.set_min_objective(&Objective, &ctx);
    opt.set_maxeval(c.no_inner_iterations);
    opt.set_ftol_rel(c.ftol_rel);
    opt.set_vector_storage(static_cast<unsigned>(c.lbfgs_storage));
    double fmin = 0.0;
    const std::vector<double> start = x;
    try {
      opt.optimize(x, fmin);
    } catch (const std::exception&) {
      // roundoff_limited and friends: NLopt leaves the best point found so far in x.
    }
    bool finite = true;
    for (double v : x) finite = finite && std::isfinite(v);
    const std::vector<double>& best = finite ? x : start;
    for (int i = 0; i < nfree; ++i) band.b[kFirstFree + i] = best[static_cast<std::size_t>(i)];
    stats.evaluations += ctx.evaluations;
  }
  const TebProblem problem = BuildProblem(band, in, c);
  stats.cost = problem.Evaluate(band, nullptr);
  return stats;
}

}  // namespace bipednav::planning
