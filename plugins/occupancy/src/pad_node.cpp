#include "pad_node.hpp"

#include "pad.hpp"
#include "publish_map.hpp"

namespace cellmap::occupancy {

NodeSpec PadNode::spec() {
  return NodeSpec("occupancy.pad", "Pads the occupied surface with ever smaller voxels (the paper's Fig. 6)")
      .input(kOccupancy, "the map to pad", Role::Unpadded)
      .output(kOccupancyOut, "one OcTree at resolution leaf / 2^levels, coarse voxels pruned")
      .describe("Closes the gaps a planner can slip through between voxels that touch only at an edge or a "
                "corner, where a thin object stands diagonally. Free cells are kept (refined); padding "
                "overrides free and unknown cells. Reports the voxels added per level (added_1, ...).");
}

void PadNode::params(ParamBinder& b) {
  b.integer("levels", levels_, 1).range(0, 4)
      .describe("each level adds a layer of voxels half the size of the previous level's (5 cm: "
                "2.5 cm, then 1.25 cm) around the occupied voxels");
}

void PadNode::run(Context& ctx) {
  auto in = ctx.input(kOccupancy);
  if (!in->tree) throw Error("occupancy.pad: the input map has no tree");
  PadStats st;
  std::shared_ptr<const octomap::OcTree> out = pad(*in->tree, levels_, &st);
  for (std::size_t i = 0; i < st.added.size(); ++i) ctx.metric("added_" + std::to_string(i + 1), std::int64_t(st.added[i]));
  publish_map(ctx, kOccupancyOut, std::move(out), in->frame);
}

}  // namespace cellmap::occupancy
