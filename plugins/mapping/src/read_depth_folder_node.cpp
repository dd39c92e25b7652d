#include "nodes.hpp"

namespace cellmap::mapping {

NodeSpec ReadDepthFolderNode::spec() {
  NodeSpec spec = NodeSpec("mapping.read_depth_folder", "Folder of depth PNGs with one camera-to-world pose per frame")
      .describe(
          "Redwood/Open3D layout: set `trajectory` to the .log (\"i j n\" then 4 rows per frame); the images are "
          "the folder's PNGs (or its depth/ subfolder's), sorted by name. 7-Scenes layout: leave `trajectory` "
          "unset; frame-XXXXXX.depth.png with frame-XXXXXX.pose.txt beside it. Intrinsics from an Open3D "
          "camera JSON (`intrinsics`) or from fx, fy, cx, cy (only read when `intrinsics` is not set).")
      .output<DepthSequence>("depth", "frames with rays and camera-to-world poses")
      .param(ParamSpec::input_path("folder").describe("folder of depth images"))
      .param(ParamSpec::input_path("trajectory").make_optional().describe("Redwood .log trajectory"))
      .param(ParamSpec::input_path("intrinsics").make_optional()
                 .describe("Open3D PinholeCameraIntrinsic JSON (e.g. camera_primesense.json)"))
      .param(ParamSpec::real("depth_scale", 0.001).range(1e-9, 1).with_unit("m/unit")
                 .describe("metres per depth unit (Redwood, 7-Scenes: 0.001)"));
  return add_pinhole_params(spec);
}

ReadDepthFolderNode::ReadDepthFolderNode(const Params& p) {
  options_.folder = p.get<std::filesystem::path>("folder");
  if (p.has("trajectory")) options_.trajectory = p.get<std::filesystem::path>("trajectory");
  if (p.has("intrinsics")) {
    options_.intrinsics = p.get<std::filesystem::path>("intrinsics");
  } else {
    options_.camera = read_pinhole_params(p);
  }
  options_.depth_scale = p.get<double>("depth_scale");
}

void ReadDepthFolderNode::run(Context& ctx) {
  auto seq = read_depth_folder(options_);
  report_sequence(ctx, *seq);
  ctx.output("depth", std::move(seq));
}

}  // namespace cellmap::mapping
