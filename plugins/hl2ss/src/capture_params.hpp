#pragma once
// The parameters of a capture, declared once for the nodes that capture (hl2ss.capture, hl2ss.stream).
#include "capture.hpp"
#include "cellmap/bind.hpp"

namespace cellmap::hl2ss {

void bind_capture_params(ParamBinder& b, CaptureOptions& o);

}  // namespace cellmap::hl2ss
