#include <fmt/format.h>

#include "nodes.hpp"

namespace cellmap::mapping {

void report_sequence(Context& ctx, const DepthSequence& seq) {
  ctx.metric("frames", static_cast<std::int64_t>(seq.frames.size()));
  ctx.metric("width", static_cast<std::int64_t>(seq.width));
  ctx.metric("height", static_cast<std::int64_t>(seq.height));
  std::int64_t rays = 0;
  for (const auto& r : seq.rays) rays += r.squaredNorm() > 0;
  ctx.metric("valid_rays", rays);
}

NodeSpec ReadStreamRecorderNode::spec() {
  return NodeSpec("mapping.read_stream_recorder", "HoloLens 2 Research Mode depth from a StreamRecorder recording")
      .describe(
          "Reads a microsoft/HoloLens2ForCV StreamRecorder folder: `<sensor>.tar` (or the extracted folder "
          "`<sensor>/`) of `<timestamp>.pgm` depth (16-bit big-endian, mm along the ray, 0 invalid) and "
          "`<timestamp>_ab.pgm` active brightness, `<sensor>_lut.bin` (one unit ray per pixel), "
          "`<sensor>_extrinsics.txt` (rig to camera) and `<sensor>_rig2world.txt` (timestamp + 16 values per "
          "frame). camera_to_world = rig2world(t) * inverse(rig2cam). Frames are loaded only when fused.")
      .output<DepthSequence>("depth", "frames with rays and camera-to-world poses")
      .param(ParamSpec::input_path("folder").describe("the recording folder holding the sensor's files"))
      .param(ParamSpec::string("sensor", "Depth Long Throw").describe("file name prefix of the depth stream"))
      .param(ParamSpec::integer("width", 320).range(1, 4096).with_unit("px").describe("image width"))
      .param(ParamSpec::integer("height", 288).range(1, 4096).with_unit("px").describe("image height"))
      .param(ParamSpec::integer("pose_tolerance", 0).at_least(0).with_unit("100 ns ticks")
                 .describe("0: every frame needs a pose at its exact timestamp; else the nearest within this"));
}

ReadStreamRecorderNode::ReadStreamRecorderNode(const Params& p) {
  options_.folder = p.get<std::filesystem::path>("folder");
  options_.sensor = p.get<std::string>("sensor");
  options_.width = p.get<int>("width");
  options_.height = p.get<int>("height");
  options_.pose_tolerance = p.get<std::int64_t>("pose_tolerance");
}

void ReadStreamRecorderNode::run(Context& ctx) {
  auto seq = read_stream_recorder(options_);
  report_sequence(ctx, *seq);
  ctx.metric("duration", (seq->frames.back().timestamp - seq->frames.front().timestamp) * 1e-7);
  ctx.output("depth", std::move(seq));
}

}  // namespace cellmap::mapping
