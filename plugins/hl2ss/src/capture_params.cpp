#include "capture_params.hpp"

#include <spdlog/spdlog.h>

namespace cellmap::hl2ss {

void bind_capture_params(ParamBinder& b, CaptureOptions& o) {
  b.string("host", o.at.host, "127.0.0.1").describe("the headset's address or name");
  b.integer("port", o.at.port, kLongThrowPort).range(1, 65535).describe("hl2ss's long-throw port");
  b.output_path("recording", o.folder, "recording")
      .describe("recording folder to create (refused when it exists and is not empty)");
  b.integer("frames", o.frames, 0).range(0, 100000000).describe("stop after this many frames; 0: at the stream's end");
  b.real("timeout", [&o](double v) { o.at.timeout = Seconds(v); }, 5).range(0.05, 600).with_unit("s")
      .describe("the longest wait for a packet before the connection counts as stalled");
  b.real("reconnect_for", [&o](double v) { o.reconnect_for = Seconds(v); }, 30).range(0, 86400)
      .with_unit("s").describe("end the capture after this long without a frame (the headset gone)");
  b.real("backoff", [&o](double v) { o.backoff = Seconds(v); }, 0.5).range(0.01, 8).with_unit("s")
      .describe("first wait before reconnecting, doubled each failed try up to 8 s");
  b.integer("divisor", o.divisor, 1).range(1, 255).describe("the device sends every n-th frame");
  b.integer("png_filter", o.png_filter, kPngFilterPaeth).range(0, 6)
      .describe("the device's PNG filter: 0 unspecified, 1 none, 2 sub, 3 up, 4 average, 5 paeth, 6 adaptive");
}

CaptureStats run_capture(Context& ctx, CaptureOptions o, const char* what) {
  auto& log = ctx.log();
  o.cancelled = [&ctx] { return ctx.cancelled(); };
  o.log = [&log](const std::string& s) { log.info("{}", s); };
  const CaptureStats st = capture(o);
  ctx.metric("frames", static_cast<std::int64_t>(st.frames));
  ctx.metric("corrupt_frames", static_cast<std::int64_t>(st.corrupt));
  ctx.metric("invalid_poses", static_cast<std::int64_t>(st.invalid_pose));
  ctx.metric("duplicate_frames", static_cast<std::int64_t>(st.duplicate));
  ctx.metric("reconnects", static_cast<std::int64_t>(st.reconnects));
  log.info("{}: {} frames in {} ({})", what, st.frames, o.folder.string(), st.ended);
  return st;
}

}  // namespace cellmap::hl2ss
