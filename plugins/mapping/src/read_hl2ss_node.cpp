#include "nodes.hpp"

namespace cellmap::mapping {

NodeSpec ReadHl2ssNode::spec() {
  return NodeSpec("mapping.read_hl2ss", "HoloLens 2 depth frames with an hl2ss calibration folder")
      .describe(
          "Rays from the hl2ss calibration (uv2xy.bin: ray = normalize([x, y, 1]); scale.bin: depth units per "
          "metre; extrinsics.bin: rig to camera, stored row-vector convention). Frames: `<timestamp>.png` or "
          "`<timestamp>.pgm` 16-bit depth images in `frames` (optional `<timestamp>_ab.*` brightness). Poses: "
          "one line per pose, `timestamp m00 m01 ... m33` (commas or spaces), the 4x4 rig-to-world matrix row by "
          "row in column-vector convention, the layout of StreamRecorder's rig2world.txt.")
      .output<DepthSequence>("depth", "frames with rays and camera-to-world poses")
      .param(ParamSpec::input_path("calibration").describe("folder with uv2xy.bin, scale.bin, extrinsics.bin"))
      .param(ParamSpec::input_path("frames").describe("folder of <timestamp>.png|pgm depth images"))
      .param(ParamSpec::input_path("poses").describe("rig-to-world poses file (see above)"))
      .param(ParamSpec::integer("width", 320).range(1, 4096).with_unit("px").describe("image width"))
      .param(ParamSpec::integer("height", 288).range(1, 4096).with_unit("px").describe("image height"))
      .param(ParamSpec::integer("pose_tolerance", 0).at_least(0).with_unit("ticks")
                 .describe("0: exact timestamp match; else the nearest pose within this"));
}

ReadHl2ssNode::ReadHl2ssNode(const Params& p) {
  options_.calibration = p.get<std::filesystem::path>("calibration");
  options_.frames = p.get<std::filesystem::path>("frames");
  options_.poses = p.get<std::filesystem::path>("poses");
  options_.width = p.get<int>("width");
  options_.height = p.get<int>("height");
  options_.pose_tolerance = p.get<std::int64_t>("pose_tolerance");
}

void ReadHl2ssNode::run(Context& ctx) {
  auto seq = read_hl2ss(options_);
  report_sequence(ctx, *seq);
  ctx.output("depth", std::move(seq));
}

}  // namespace cellmap::mapping
