#include "read_depth_folder_node.hpp"
#include "depth_readers.hpp"
#include "paced_release.hpp"

namespace cellmap::mapping {

NodeSpec ReadDepthFolderNode::spec() {
  return NodeSpec("mapping.read_depth_folder", "Folder of depth PNGs with one camera-to-world pose per frame")
      .live_source(LiveOrigin::Files)
      .describe(
          "Redwood/Open3D layout: set `trajectory` to the .log (\"i j n\" then 4 rows per frame); the images are "
          "the folder's PNGs (or its depth/ subfolder's), sorted by name. 7-Scenes layout: leave `trajectory` "
          "unset; frame-XXXXXX.depth.png with frame-XXXXXX.pose.txt beside it. Intrinsics from an Open3D "
          "camera JSON (`intrinsics`) or from fx, fy, cx, cy (only read when `intrinsics` is not set).")
      .output(kDepth, "frames with rays and camera-to-world poses");
}

void ReadDepthFolderNode::params(ParamBinder& b) {
  b.input_path("folder", options_.folder).describe("folder of depth images");
  b.input_path("trajectory", options_.trajectory).make_optional().describe("Redwood .log trajectory");
  b.input_path("intrinsics", options_.intrinsics).make_optional()
      .describe("Open3D PinholeCameraIntrinsic JSON (e.g. camera_primesense.json)");
  b.real("depth_scale", options_.depth_scale, 0.001).range(1e-9, 1).with_unit("m/unit")
      .describe("metres per depth unit (Redwood, 7-Scenes: 0.001)");
  pinhole_params(b, options_.camera, [this] { return !options_.intrinsics; });
  pace_param(b, pace_);
  b.real("rate", rate_, 30).range(0.01, 10000).with_unit("Hz")
      .when([this] { return pace_ > 0; }, "times a paced release: it is read only with pace above 0")
      .describe("the frames' rate as recorded, for `pace` (the folder's frames carry no times; Redwood, 7-Scenes: 30)");
}

void ReadDepthFolderNode::run(Context& ctx) {
  // A frame's timestamp is its index.
  const auto seq = release_paced(ctx, kDepth, read_depth_folder(options_), pace_, 1.0 / rate_);
  report_sequence(ctx, *seq);
}

}  // namespace cellmap::mapping
