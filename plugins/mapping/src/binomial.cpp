#include "binomial.hpp"

#include <math.h>  // lgamma_r and M_PI: std::lgamma writes the global signgam, a race when nodes run side by side

#include <algorithm>
#include <cmath>

namespace cellmap::mapping {

namespace {

// log(n!) - log(sqrt(2 pi n) (n / e)^n), Stirling's error: a series for large n, lgamma (exact enough there)
// for small n.
double stirling_error(double n) {
  if (n > 15) {
    const double nn = n * n;
    return (1.0 / 12 - (1.0 / 360 - (1.0 / 1260 - (1.0 / 1680 - 1.0 / (1188 * nn)) / nn) / nn) / nn) / n;
  }
  int sign = 0;
  return lgamma_r(n + 1, &sign) - (n + 0.5) * std::log(n) + n - 0.5 * std::log(2 * M_PI);
}

// x log(x / m) + m - x without the cancellation of its terms near x = m.
double deviance(double x, double m) {
  if (std::abs(x - m) < 0.1 * (x + m)) {
    double v = (x - m) / (x + m), s = (x - m) * v, term = 2 * x * v;
    v *= v;
    for (int j = 1; j < 1000; ++j) {
      term *= v;
      const double next = s + term / (2 * j + 1);
      if (next == s) return next;
      s = next;
    }
    return s;
  }
  return x * std::log(x / m) + m - x;
}

// Loader's saddle-point form ("Fast and accurate computation of binomial probabilities", 2000): relative error
// near 1e-15 at any n, where differences of lgamma lose about log10(n) digits (3e-5 at n = 1e10).
}  // namespace

double binomial_probability(double n, double k, double p) {
  if (k == 0) return std::exp(n * std::log1p(-p));
  if (k == n) return std::exp(n * std::log(p));
  const double q = 1 - p;
  const double lc = stirling_error(n) - stirling_error(k) - stirling_error(n - k) - deviance(k, n * p) -
                    deviance(n - k, n * q);
  return std::exp(lc) * std::sqrt(n / (2 * M_PI * k * (n - k)));
}

std::uint64_t binomial(std::uint64_t n, double p, WyRand& g) {
  if (n == 0 || !(p > 0)) return 0;
  if (p >= 1) return n;
  const double nd = static_cast<double>(n);
  const auto mode = std::min<std::uint64_t>(n, static_cast<std::uint64_t>(std::floor((nd + 1) * p)));
  const double md = static_cast<double>(mode);
  const double at_mode = binomial_probability(nd, md, p);
  const double odds = p / (1 - p);
  double u = static_cast<double>(g() >> 11) * 0x1.0p-53;
  // Outcomes are taken in the order mode, mode + 1, mode - 1, mode + 2, ...; any fixed order gives the
  // distribution, and this one reaches the likely outcomes first.
  u -= at_mode;
  if (u < 0) return mode;
  double up = at_mode, down = at_mode;
  std::uint64_t hi = mode, lo = mode;
  for (;;) {
    if (hi < n) {
      up *= static_cast<double>(n - hi) / static_cast<double>(hi + 1) * odds;
      ++hi;
      if ((u -= up) < 0) return hi;
    }
    if (lo > 0) {
      down *= static_cast<double>(lo) / static_cast<double>(n - lo + 1) / odds;
      --lo;
      if ((u -= down) < 0) return lo;
    }
    // Both tails spent (or below what a double can add to u): what is left of u is rounding.
    if ((hi == n || up < 1e-300) && (lo == 0 || down < 1e-300)) return mode;
  }
}

}  // namespace cellmap::mapping
