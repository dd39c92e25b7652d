#include "binomial.hpp"

#include <math.h>  // lgamma_r: std::lgamma writes the global signgam, a race when nodes run side by side

#include <algorithm>
#include <cmath>

namespace cellmap::mapping {

namespace {

double log_choose(double n, double k) {
  int sign = 0;
  return lgamma_r(n + 1, &sign) - lgamma_r(k + 1, &sign) - lgamma_r(n - k + 1, &sign);
}

}  // namespace

std::uint64_t binomial(std::uint64_t n, double p, WyRand& g) {
  if (n == 0 || !(p > 0)) return 0;
  if (p >= 1) return n;
  const double nd = static_cast<double>(n);
  const auto mode = std::min<std::uint64_t>(n, static_cast<std::uint64_t>(std::floor((nd + 1) * p)));
  const double md = static_cast<double>(mode);
  const double at_mode = std::exp(log_choose(nd, md) + md * std::log(p) + (nd - md) * std::log1p(-p));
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
