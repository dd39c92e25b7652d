#include "read_hl2ss_node.hpp"
#include "depth_readers.hpp"
#include "paced_release.hpp"

namespace cellmap::mapping {

NodeSpec ReadHl2ssNode::spec() {
  return NodeSpec("mapping.read_hl2ss", "HoloLens 2 depth frames with an hl2ss calibration folder")
      .live_source(LiveOrigin::Files)
      .describe(
          "Rays from the hl2ss calibration (uv2xy.bin: ray = normalize([x, y, 1]); scale.bin: depth units per "
          "metre; extrinsics.bin: rig to camera, stored row-vector convention). Frames: `<timestamp>.png` or "
          "`<timestamp>.pgm` 16-bit depth images in `frames` (optional `<timestamp>_ab.*` brightness). Poses: "
          "one line per pose, `timestamp m00 m01 ... m33` (commas or spaces), the 4x4 rig-to-world matrix row by "
          "row in column-vector convention, the layout of StreamRecorder's rig2world.txt.")
      .output(kDepth, "frames with rays and camera-to-world poses");
}

void ReadHl2ssNode::params(ParamBinder& b) {
  b.input_path("calibration", options_.calibration).describe("folder with uv2xy.bin, scale.bin, extrinsics.bin");
  b.input_path("frames", options_.frames).describe("folder of <timestamp>.png|pgm depth images");
  b.input_path("poses", options_.poses).describe("rig-to-world poses file (see above)");
  b.integer("width", options_.width, 320).range(1, 4096).with_unit("px").describe("image width");
  b.integer("height", options_.height, 288).range(1, 4096).with_unit("px").describe("image height");
  b.integer("pose_tolerance", options_.pose_tolerance, 0).at_least(0).with_unit("ticks")
      .describe("0: exact timestamp match; else the nearest pose within this");
  pace_param(b, pace_);
}

void ReadHl2ssNode::run(Context& ctx) {
  const auto seq = release_paced(ctx, kDepth, read_hl2ss(options_), pace_, 1e-7);  // 100 ns ticks
  report_sequence(ctx, *seq);
}

}  // namespace cellmap::mapping
