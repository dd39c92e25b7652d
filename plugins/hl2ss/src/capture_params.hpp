#pragma once
// What the nodes that capture (hl2ss.capture, hl2ss.stream) share: their parameters, declared once, and the capture
// run from a node.
#include "capture.hpp"
#include "cellmap/bind.hpp"
#include "cellmap/context.hpp"

namespace cellmap::hl2ss {

void bind_capture_params(ParamBinder& b, CaptureOptions& o);

// Runs the capture with the context's cancel and log, and reports its counts as the node's metrics.
CaptureStats run_capture(Context& ctx, CaptureOptions o, const char* what);

}  // namespace cellmap::hl2ss
