#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/sdk.hpp"

namespace cellmap::filters {

enum class NanPolicy { Reject, Drop };

// The `nan` parameter every node declares, into `policy`.
ParamBinding& nan_param(ParamBinder& b, NanPolicy& policy);

// The cloud a node works on: `in` itself when every point is finite, else (policy Drop) a copy without the
// non-finite points. Throws a one-line Error naming the port and the first bad point (policy Reject), or when
// the cloud is empty or nothing finite is left.
std::shared_ptr<const PointCloud> usable_cloud(const std::shared_ptr<const PointCloud>& in, const std::string& port,
                                               NanPolicy policy, std::size_t* dropped = nullptr);

// Throws Error("<what> is empty") for a cloud without points, and Error for one beyond the 32-bit point index.
void require_points(const PointCloud& c, const std::string& what);

}  // namespace cellmap::filters
