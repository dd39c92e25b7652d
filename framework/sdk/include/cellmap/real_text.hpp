#pragma once
#include <string>

namespace cellmap {

// How a real parameter's text reads: a decimal number ("0.05", "-1e-3"), YAML's non-finite spellings (.nan, .inf,
// -.inf) and strtod's (nan, inf, infinity), or neither. Overflow (1e400) is NotFinite; underflow reads as 0.
enum class RealText { Number, NotFinite, NotANumber };
RealText parse_real_text(const std::string& text, double& out);

}  // namespace cellmap
