#pragma once
#include <string>
#include <vector>

namespace cellmap::engine {

// " (did you mean 'x'?)" for the closest candidate within a small edit distance, else "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace cellmap::engine
