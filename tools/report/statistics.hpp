// Statistics of sweep outcomes.
//  - Wilson score interval for a binomial proportion (Wilson 1927; Newcombe 1998, method 3):
//      p = k / n,  centre = (p + z^2 / 2n) / (1 + z^2 / n),
//      half width = z / (1 + z^2 / n) * sqrt(p (1 - p) / n + z^2 / 4n^2),
//    z = 1.959964 for 95 %; n = 0 gives [0, 1].
//  - McNemar's test on paired successes, exact: of the b + c discordant pairs (b: success only in
//    the first, c: only in the second), under H0 each is a fair coin, so the two-sided p-value is
//    min(1, 2 * P[X <= min(b, c)]), X ~ Binomial(b + c, 1/2); 1 when there are none.
//  - Quantiles by linear interpolation between order statistics (R's type 7, numpy's default).
#pragma once

#include <vector>

namespace bipednav::report {

struct Proportion {
  int successes = 0;
  int trials = 0;
  double value = 0.0;  // successes / trials (0 when trials = 0)
  double lower = 0.0;  // Wilson 95 %
  double upper = 1.0;
};

/// The proportion and its Wilson interval at `z` (default 95 %).
Proportion Wilson(int successes, int trials, double z = 1.959963984540054);

/// Exact two-sided McNemar p-value from the discordant counts b and c.
double McNemarExactP(int b, int c);

/// The q-quantile (q in [0, 1]) of `values` (need not be sorted); NaN when empty.
double Quantile(std::vector<double> values, double q);

/// The mean; NaN when empty.
double Mean(const std::vector<double>& values);

}  // namespace bipednav::report
