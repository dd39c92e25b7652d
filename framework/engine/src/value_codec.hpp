#pragma once
#include <string>
#include <string_view>

#include "cellmap/data.hpp"

namespace cellmap::engine {

// The file form of a published value, for the node cache on disk (`cellmap run --cache DIR`). Appends to `out`
// and returns true; false when the type has none (a depth_sequence loads its frames lazily from the recording,
// a plugin's own type is unknown here): such a node runs again, and what it feeds can still come from the cache.
bool encode_value(const Data& value, std::string& out);

// The value back from what encode_value wrote for `type`. Throws std::runtime_error when the bytes are not one
// whole value (truncated, or a count larger than what is left).
DataPtr decode_value(std::string_view type, std::string_view bytes);

}  // namespace cellmap::engine
