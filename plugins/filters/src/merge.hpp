#pragma once
#include <memory>
#include <vector>

#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"

namespace cellmap::filters {

// Concatenation in order. Normals (colours) are kept only when every part has them. All parts must share a
// frame: merging clouds of different frames is a wiring mistake, so it throws naming the first mismatch.
PointCloud merge_clouds(const std::vector<std::shared_ptr<const PointCloud>>& parts);

}  // namespace cellmap::filters
