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

void CaptureNode::params(ParamBinder& b) {
  b.string("host", options_.at.host, "127.0.0.1").describe("the headset's address or name");
  b.integer("port", options_.at.port, kLongThrowPort).range(1, 65535).describe("hl2ss's long-throw port");
  b.output_path("recording", options_.folder, "recording")
      .describe("recording folder to create (refused when it exists and is not empty)");
  b.integer("frames", options_.frames, 0).range(0, 100000000).describe("stop after this many frames; 0: at the stream's end");
  b.real("timeout", [this](double v) { options_.at.timeout = Seconds(v); }, 5).range(0.05, 600).with_unit("s")
      .describe("the longest wait for a packet before the connection counts as stalled");
  b.real("reconnect_for", [this](double v) { options_.reconnect_for = Seconds(v); }, 30).range(0, 86400)
      .with_unit("s").describe("end the capture after this long without a frame (the headset gone)");
  b.real("backoff", [this](double v) { options_.backoff = Seconds(v); }, 0.5).range(0.01, 8).with_unit("s")
      .describe("first wait before reconnecting, doubled each failed try up to 8 s");
  b.integer("divisor", options_.divisor, 1).range(1, 255).describe("the device sends every n-th frame");
  b.integer("png_filter", options_.png_filter, kPngFilterPaeth).range(0, 6)
      .describe("the device's PNG filter: 0 unspecified, 1 none, 2 sub, 3 up, 4 average, 5 paeth, 6 adaptive");
}

void CaptureNode::run(Context& ctx) {
  auto& log = ctx.log();
  CaptureOptions o = options_;
  o.cancelled = [&ctx] { return ctx.cancelled(); };
  o.log = [&log](const std::string& s) { log.info("{}", s); };
  const CaptureStats st = capture(o);
  ctx.metric("frames", static_cast<std::int64_t>(st.frames));
  ctx.metric("corrupt_frames", static_cast<std::int64_t>(st.corrupt));
  ctx.metric("invalid_poses", static_cast<std::int64_t>(st.invalid_pose));
  ctx.metric("duplicate_frames", static_cast<std::int64_t>(st.duplicate));
  ctx.metric("reconnects", static_cast<std::int64_t>(st.reconnects));
  log.info("capture: {} frames in {} ({})", st.frames, options_.folder.string(), st.ended);
  if (st.cancelled) throw Cancelled();
}

}  // namespace cellmap::hl2ss
