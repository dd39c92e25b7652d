#pragma once
#include <string>

#include "cellmap/context.hpp"

namespace cellmap::zones {

// Writes text to the staged file for `path` (both writer nodes put text files in place this way).
void write_staged(Context& ctx, const std::string& path, const std::string& text);

}  // namespace cellmap::zones
