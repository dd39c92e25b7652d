#pragma once
// What the depth readers' nodes share.
#include <functional>

#include "cellmap/sdk.hpp"
#include "ray_tables.hpp"

namespace cellmap::mapping {

// Figures every depth reader reports.
void report_sequence(Context& ctx, const DepthSequence& seq);
// fx, fy, cx, cy of the readers that take a pinhole camera as parameters, declared in one place; `applies`
// (when given) says when they are read.
void pinhole_params(ParamBinder& b, Pinhole& camera, std::function<bool()> applies = {});

}  // namespace cellmap::mapping
