#pragma once
#include <cstdint>

#include "rng.hpp"

namespace cellmap::mapping {

// A Binomial(n, p) variate by inversion, searching outward from the mode: exact up to floating-point rounding
// (the probabilities come from lgamma and one-step recurrences), about sqrt(n p (1 - p)) steps. Written here
// because standard libraries' binomial samplers have shipped with biased or hanging corner cases.
std::uint64_t binomial(std::uint64_t n, double p, WyRand& g);

}  // namespace cellmap::mapping
