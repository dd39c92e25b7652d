#include "capture_node.hpp"

#include <spdlog/spdlog.h>

namespace cellmap::hl2ss {

NodeSpec CaptureNode::spec() {
  return NodeSpec("hl2ss.capture", "Record a HoloLens 2's long-throw stream (hl2ss) into a StreamRecorder folder")
      .describe(
          "Connects to hl2ss's long-throw stream at host:port, fetches the calibration (mode 2) and refuses one "
          "that does not fit before any frame, then records frames with rig-to-world poses (mode 1) into "
          "`recording` in the StreamRecorder folder layout, which mapping.read_stream_recorder reads. Each frame is "
          "on disk when it is recorded: the recording is written in place, not staged, so whatever ends the "
          "capture (the stream, `frames`, Ctrl-C) leaves every frame so far. A dropped or stalled connection "
          "reconnects with back-off and one log line; a corrupt frame, a frame with an invalid pose and a repeated "
          "timestamp are skipped and counted. Ends after `frames` frames, or when no frame came for "
          "`reconnect_for`.");
}

void CaptureNode::params(ParamBinder& b) { bind_capture_params(b, options_); }

void CaptureNode::run(Context& ctx) {
  if (run_capture(ctx, options_, "capture").cancelled) throw Cancelled();
}

}  // namespace cellmap::hl2ss
