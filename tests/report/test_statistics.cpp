// Statistics against published values: Wilson intervals from Newcombe (1998, Stat. Med. 17,
// Table I, method 3), McNemar's exact p-values from the binomial distribution computed by hand,
// quantiles as numpy's default (linear) computes them.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/report/statistics.hpp"

namespace bipednav::report {
namespace {

TEST(Wilson, MatchesNewcombesTable) {
  struct Case { int k, n; double lo, hi; };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611},
                        Case{1, 29, 0.0061, 0.1718}}) {
    const Proportion p = Wilson(c.k, c.n);
    EXPECT_NEAR(p.lower, c.lo, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(p.upper, c.hi, 5e-5) << c.k << "/" << c.n;
    EXPECT_DOUBLE_EQ(p.value, static_cast<double>(c.k) / c.n);
  }
  const Proportion all = Wilson(20, 20);  // the mirror image of 0/20
  EXPECT_NEAR(all.lower, 1.0 - 0.1611, 5e-5);
  EXPECT_DOUBLE_EQ(all.upper, 1.0);
  const Proportion none = Wilson(0, 0);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_EQ(none.upper, 1.0);
}

TEST(Wilson, BoundsNeverOnTheWrongSideOfTheRate) {
  // Exactly 0 and 1 at the ends (0/12 once gave a lower bound of 3e-17, above the rate), and the
  // interval always holds the rate.
  for (int n = 1; n <= 300; ++n) {
    EXPECT_EQ(Wilson(0, n).lower, 0.0) << n;
    EXPECT_EQ(Wilson(n, n).upper, 1.0) << n;
    for (int k = 0; k <= n; ++k) {
      const Proportion p = Wilson(k, n);
      EXPECT_LE(p.lower, p.value) << k << "/" << n;
      EXPECT_GE(p.upper, p.value) << k << "/" << n;
    }
  }
}

TEST(McNemar, ExactBinomialTails) {
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 0), 1.0);
  EXPECT_NEAR(McNemarExactP(0, 5), 2.0 / 32.0, 1e-12);                  // 2 * (1/2)^5
  EXPECT_NEAR(McNemarExactP(8, 2), 2.0 * (1 + 10 + 45) / 1024.0, 1e-12);  // 2 * P[X <= 2], n = 10
  EXPECT_DOUBLE_EQ(McNemarExactP(4, 4), 1.0);                            // capped at 1
  EXPECT_DOUBLE_EQ(McNemarExactP(3, 7), McNemarExactP(7, 3));
  // Large counts: the exact tail approaches the continuity-corrected normal approximation.
  const double b = 300, c = 360, z = (std::abs(b - c) - 1.0) / std::sqrt(b + c);
  EXPECT_NEAR(McNemarExactP(300, 360), std::erfc(z / std::sqrt(2.0)), 2e-3);
}

TEST(Quantile, LinearBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 0.1), 1.3);  // numpy.quantile([1,2,3,4], 0.1)
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({7}, 0.9), 7.0);
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
  EXPECT_DOUBLE_EQ(Mean({1, 2, 6}), 3.0);
}

}  // namespace
}  // namespace bipednav::report
