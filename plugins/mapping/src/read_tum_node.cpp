#include "read_tum_node.hpp"
#include "depth_readers.hpp"
#include "paced_release.hpp"

namespace cellmap::mapping {

NodeSpec ReadTumNode::spec() {
  return NodeSpec("mapping.read_tum", "TUM RGB-D depth sequence with groundtruth poses")
      .live_source(LiveOrigin::Files)
      .describe(
          "Frames from `depth_list` (\"timestamp path\" lines; when absent, depth/<timestamp>.png), each with the "
          "groundtruth pose (\"timestamp tx ty tz qx qy qz qw\") nearest in time within `tolerance`. Pinhole "
          "z-depth; value * depth_scale = metres (TUM: 1/5000).")
      .output(kDepth, "frames with rays and camera-to-world poses");
}

void ReadTumNode::params(ParamBinder& b) {
  b.input_path("folder", options_.folder).describe("the sequence folder");
  b.string("depth_list", options_.depth_list, "depth.txt").describe("frame list, relative to folder");
  b.string("groundtruth", options_.groundtruth, "groundtruth.txt").describe("pose file, relative to folder");
  b.real("tolerance", options_.tolerance, 0.02).range(0, 10).with_unit("s")
      .describe("largest time between a frame and its pose");
  b.real("depth_scale", options_.depth_scale, 0.0002).range(1e-9, 1).with_unit("m/unit").describe("metres per depth unit");
  pinhole_params(b, options_.camera);
  pace_param(b, pace_);
}

void ReadTumNode::run(Context& ctx) {
  const auto seq = release_paced(ctx, kDepth, read_tum(options_), pace_, 1e-6);  // the reader keeps microseconds
  report_sequence(ctx, *seq);
}

}  // namespace cellmap::mapping
