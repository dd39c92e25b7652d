#include <fmt/format.h>

#include "read_stream_recorder_node.hpp"
#include "depth_readers.hpp"
#include "paced_release.hpp"

namespace cellmap::mapping {

NodeSpec ReadStreamRecorderNode::spec() {
  return NodeSpec("mapping.read_stream_recorder", "HoloLens 2 Research Mode depth from a StreamRecorder recording")
      .live_source(LiveOrigin::Files)
      .describe(
          "Reads a microsoft/HoloLens2ForCV StreamRecorder folder: `<sensor>.tar` (or the extracted folder "
          "`<sensor>/`) of `<timestamp>.pgm` depth (16-bit big-endian, mm along the ray, 0 invalid) and "
          "`<timestamp>_ab.pgm` active brightness, `<sensor>_lut.bin` (one unit ray per pixel), "
          "`<sensor>_extrinsics.txt` (rig to camera) and `<sensor>_rig2world.txt` (timestamp + 16 values per "
          "frame). camera_to_world = rig2world(t) * inverse(rig2cam). Frames are loaded only when fused.")
      .output(kDepth, "frames with rays and camera-to-world poses");
}

void ReadStreamRecorderNode::params(ParamBinder& b) {
  using Layout = kit::StreamRecorderLayout;
  b.input_path("folder", options_.folder).describe("the recording folder holding the sensor's files");
  b.string("sensor", options_.sensor, Layout::kLongThrow).describe("file name prefix of the depth stream");
  b.integer("width", options_.width, Layout::kWidth).range(1, 4096).with_unit("px").describe("image width");
  b.integer("height", options_.height, Layout::kHeight).range(1, 4096).with_unit("px").describe("image height");
  b.integer("pose_tolerance", options_.pose_tolerance, 0).at_least(0).with_unit("100 ns ticks")
      .describe("0: every frame needs a pose at its exact timestamp; else the nearest within this");
  pace_param(b, pace_);
}

void ReadStreamRecorderNode::run(Context& ctx) {
  constexpr double kTick = 1e-7;  // 100 ns
  const auto seq = release_paced(ctx, kDepth, read_stream_recorder(options_), pace_, kTick);
  report_sequence(ctx, *seq);
  ctx.metric("duration", static_cast<double>(seq->frames.back().timestamp - seq->frames.front().timestamp) * kTick);
}

}  // namespace cellmap::mapping
