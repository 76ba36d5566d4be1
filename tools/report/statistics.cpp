#include "tools/report/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace bipednav::report {

Proportion Wilson(int k, int n, double z) {
  Proportion p;
  p.successes = k;
  p.trials = n;
  if (n <= 0) return p;
  const double phat = static_cast<double>(k) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (phat + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(phat * (1.0 - phat) / n + z2 / (4.0 * n * static_cast<double>(n)));
  p.value = phat;
  // The interval contains phat; rounding must not put a bound on its wrong side (k = 0 gave a
  // lower bound of 3e-17 above the rate, which matplotlib refuses as a negative error bar).
  p.lower = k == 0 ? 0.0 : std::min(phat, std::max(0.0, centre - half));
  p.upper = k == n ? 1.0 : std::max(phat, std::min(1.0, centre + half));
  return p;
}

double McNemarExactP(int b, int c) {
  const int n = b + c;
  if (n == 0) return 1.0;
  const int k = std::min(b, c);
  // P[X <= k] for X ~ Binomial(n, 1/2), summed in log space so large n does not overflow.
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) {
    const double log_term = std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0);
    tail += std::exp(log_term);
  }
  return std::min(1.0, 2.0 * tail);
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double h = (v.size() - 1) * std::clamp(q, 0.0, 1.0);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - lo) * (v[hi] - v[lo]);
}

double Mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / v.size();
}

}  // namespace bipednav::report
