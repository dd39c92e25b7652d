#include "edit_node.hpp"

#include <octomap/OcTree.h>

#include "edits.hpp"
#include "publish_map.hpp"

namespace cellmap::occupancy {

NodeSpec EditNode::spec() {
  return NodeSpec("occupancy.edit", "Applies voxel edits to a map, positions snapped to its grid")
      .input(kOccupancy, "the map")
      .input(kVoxelEdits, "the edits, in the map's frame")
      .output(kOccupancyOut, "the edited map")
      .describe("Snaps to the voxel containing each position at the map's own resolution (edit before "
                "occupancy.pad for 5 cm voxels). Added voxels get the clamping maximum, removed ones the "
                "clamping minimum. Reports <op>_edits and <op>_voxels per op, and skipped.");
}

void EditNode::params(ParamBinder& b) {
  b.boolean("strict", strict_, true).describe("removing or moving a voxel that is not occupied is an error (false: skipped)");
}

void EditNode::run(Context& ctx) {
  auto in = ctx.input(kOccupancy);
  auto edits = ctx.input(kVoxelEdits);
  if (!in->tree) throw Error("occupancy.edit: the input map has no tree");
  if (edits->frame != in->frame)
    throw Error("occupancy.edit: edits are in frame '" + edits->frame + "', the map in '" + in->frame + "'");
  auto tree = std::make_shared<octomap::OcTree>(*in->tree);
  EditStats st;
  apply_edits(*tree, *edits, strict_, &st);
  for (const char* op : {"add", "remove", "move", "fill_box", "clear_box"}) {
    ctx.metric(std::string(op) + "_edits", st.edits[op]);
    ctx.metric(std::string(op) + "_voxels", st.voxels[op]);
  }
  ctx.metric("skipped", st.skipped);
  publish_map(ctx, kOccupancyOut, std::move(tree), in->frame);
}

}  // namespace cellmap::occupancy
