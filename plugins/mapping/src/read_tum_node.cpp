#include "nodes.hpp"

namespace cellmap::mapping {

NodeSpec ReadTumNode::spec() {
  NodeSpec spec = NodeSpec("mapping.read_tum", "TUM RGB-D depth sequence with groundtruth poses")
      .describe(
          "Frames from `depth_list` (\"timestamp path\" lines; when absent, depth/<timestamp>.png), each with the "
          "groundtruth pose (\"timestamp tx ty tz qx qy qz qw\") nearest in time within `tolerance`. Pinhole "
          "z-depth; value * depth_scale = metres (TUM: 1/5000).")
      .output<DepthSequence>("depth", "frames with rays and camera-to-world poses")
      .param(ParamSpec::input_path("folder").describe("the sequence folder"))
      .param(ParamSpec::string("depth_list", "depth.txt").describe("frame list, relative to folder"))
      .param(ParamSpec::string("groundtruth", "groundtruth.txt").describe("pose file, relative to folder"))
      .param(ParamSpec::real("tolerance", 0.02).range(0, 10).with_unit("s")
                 .describe("largest time between a frame and its pose"))
      .param(ParamSpec::real("depth_scale", 0.0002).range(1e-9, 1).with_unit("m/unit")
                 .describe("metres per depth unit"));
  return add_pinhole_params(spec);
}

ReadTumNode::ReadTumNode(const Params& p) {
  options_.folder = p.get<std::filesystem::path>("folder");
  options_.depth_list = p.get<std::string>("depth_list");
  options_.groundtruth = p.get<std::string>("groundtruth");
  options_.tolerance = p.get<double>("tolerance");
  options_.camera = read_pinhole_params(p);
  options_.depth_scale = p.get<double>("depth_scale");
}

void ReadTumNode::run(Context& ctx) {
  auto seq = read_tum(options_);
  report_sequence(ctx, *seq);
  ctx.output("depth", std::move(seq));
}

}  // namespace cellmap::mapping
