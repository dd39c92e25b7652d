#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "binomial.hpp"

namespace cellmap::mapping {
namespace {

double log_pmf(double n, double k, double p) {
  return std::lgamma(n + 1) - std::lgamma(k + 1) - std::lgamma(n - k + 1) + k * std::log(p) + (n - k) * std::log1p(-p);
}

// Small n: every outcome's frequency against the exact probability (chi-square, cells with expectation >= 5
// pooled into the tails).
TEST(Binomial, FrequenciesMatchTheExactDistribution) {
  struct Case { std::uint64_t n; double p; };
  for (const Case c : {Case{20, 0.3}, Case{7, 0.95}, Case{300, 0.01}, Case{60, 0.5}}) {
    WyRand g(12345 + c.n);
    const int draws = 200000;
    std::vector<double> seen(c.n + 1, 0);
    for (int i = 0; i < draws; ++i) {
      const auto k = binomial(c.n, c.p, g);
      ASSERT_LE(k, c.n);
      seen[k] += 1;
    }
    double chi2 = 0, pooled_seen = 0, pooled_expected = 0;
    int cells = 0;
    for (std::uint64_t k = 0; k <= c.n; ++k) {
      const double e = draws * std::exp(log_pmf(c.n, k, c.p));
      pooled_seen += seen[k];
      pooled_expected += e;
      if (pooled_expected >= 5) {
        chi2 += (pooled_seen - pooled_expected) * (pooled_seen - pooled_expected) / pooled_expected;
        pooled_seen = pooled_expected = 0;
        ++cells;
      }
    }
    // Upper 0.001 point of chi-square with cells - 1 dof (Wilson-Hilferty).
    const double dof = cells - 1, a = 2.0 / (9.0 * dof);
    EXPECT_LT(chi2, dof * std::pow(1.0 - a + 3.0902 * std::sqrt(a), 3.0)) << "n " << c.n << " p " << c.p;
  }
}

// Large n, as the sampler uses it (up to 2e9 points over a few hundred blocks): mean and variance.
TEST(Binomial, MeanAndVarianceForLargeN) {
  struct Case { std::uint64_t n; double p; int draws; };  // a draw takes about sqrt(n p (1 - p)) steps
  for (const Case c : {Case{1000000, 0.004, 20000}, Case{2000000000, 0.37, 2000}, Case{2000000000, 3e-9, 20000},
                       Case{50000, 0.9999, 20000}}) {
    WyRand g(99 + c.n);
    const int draws = c.draws;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < draws; ++i) {
      const double k = static_cast<double>(binomial(c.n, c.p, g));
      sum += k;
      sum2 += k * k;
    }
    const double mean = sum / draws, var = sum2 / draws - mean * mean;
    const double mu = c.n * c.p, sigma2 = c.n * c.p * (1 - c.p);
    EXPECT_NEAR(mean, mu, 5 * std::sqrt(sigma2 / draws)) << "n " << c.n << " p " << c.p;
    EXPECT_NEAR(var / sigma2, 1.0, 5 * std::sqrt(2.0 / draws)) << "n " << c.n << " p " << c.p;
  }
}

// The probabilities the search walks through must add up to one at the sampler's largest n and beyond: the
// lgamma differences used before lost 1.7e-6 of the mass at n = 1e9.
TEST(Binomial, ProbabilitiesAddUpToOneAtLargeN) {
  for (const double n : {1e9, 1e10}) {
    const double p = 0.37, sigma = std::sqrt(n * p * (1 - p)), mode = std::floor((n + 1) * p);
    double sum = 0;
    for (double k = mode - 40 * sigma; k <= mode + 40 * sigma; k += 1) sum += binomial_probability(n, k, p);
    EXPECT_NEAR(sum, 1.0, 1e-9) << "n " << n;
  }
  EXPECT_NEAR(binomial_probability(20, 6, 0.3), std::exp(log_pmf(20, 6, 0.3)), 1e-13);
  EXPECT_NEAR(binomial_probability(7, 7, 0.95), std::pow(0.95, 7), 1e-13);
}

TEST(Binomial, EdgesAreExact) {
  WyRand g(1);
  EXPECT_EQ(binomial(0, 0.5, g), 0u);
  EXPECT_EQ(binomial(10, 0.0, g), 0u);
  EXPECT_EQ(binomial(10, 1.0, g), 10u);
  EXPECT_EQ(binomial(4000000000ull, 1.0, g), 4000000000ull);
}

}  // namespace
}  // namespace cellmap::mapping
