#pragma once
#include <cstdint>

#include "rng.hpp"

namespace cellmap::mapping {

// A Binomial(n, p) variate by inversion, searching outward from the mode: exact up to floating-point rounding
// (the mode's probability in Loader's saddle-point form, then one-step recurrences), about sqrt(n p (1 - p))
// steps. Written here
// because standard libraries' binomial samplers have shipped with biased or hanging corner cases.
std::uint64_t binomial(std::uint64_t n, double p, WyRand& g);

// P(X = k) for X ~ Binomial(n, p), 0 < p < 1, 0 <= k <= n.
double binomial_probability(double n, double k, double p);

}  // namespace cellmap::mapping
