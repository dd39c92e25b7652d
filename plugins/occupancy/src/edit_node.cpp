#include <octomap/OcTree.h>

#include <fstream>

#include "edits.hpp"
#include "nodes.hpp"

namespace cellmap::occupancy {

NodeSpec ReadEditsNode::spec() {
  return NodeSpec("occupancy.read_edits", "Reads a voxel edit file (YAML or JSON) the headset sends back")
      .output<VoxelEditSet>("voxel_edits", "the edits, in file order")
      .param(ParamSpec::input_path("path").make_required().describe("the edit file (.yaml, .yml or .json)"))
      .describe("Ops: add/remove (at), move (from, to), fill_box/clear_box (min, max); positions in metres in "
                "the file's frame. Errors name file:line:col and the edit.");
}

ReadEditsNode::ReadEditsNode(const Params& p) { path_ = p.get<std::filesystem::path>("path").string(); }

void ReadEditsNode::run(Context& ctx) {
  auto set = std::make_shared<VoxelEditSet>(read_edits(path_));
  ctx.metric("edits", std::int64_t(set->edits.size()));
  ctx.output("voxel_edits", std::move(set));
}

NodeSpec WriteEditsNode::spec() {
  return NodeSpec("occupancy.write_edits", "Writes voxel edits as YAML or JSON (by the file's extension)")
      .input<VoxelEditSet>("voxel_edits", "the edits")
      .param(ParamSpec::output_path("path", "edits.yaml").describe(".json writes JSON, anything else YAML"))
      .describe("Reading the file back with occupancy.read_edits gives the same edits, numbers bit-identical.");
}

WriteEditsNode::WriteEditsNode(const Params& p) { path_ = p.get<std::filesystem::path>("path").string(); }

void WriteEditsNode::run(Context& ctx) {
  auto set = ctx.input<VoxelEditSet>("voxel_edits");
  const std::filesystem::path final_path = path_;
  const std::filesystem::path tmp = ctx.stage_file(final_path);
  // The format follows the final name, not the staging name.
  const bool json = final_path.extension() == ".json";
  std::ofstream f(tmp);
  if (!f) throw Error(tmp.string() + ": cannot open for writing");
  f << edits_to_text(*set, json);
  if (!f.flush()) throw Error(final_path.string() + ": write failed");
  ctx.metric("edits", std::int64_t(set->edits.size()));
}

NodeSpec EditNode::spec() {
  return NodeSpec("occupancy.edit", "Applies voxel edits to a map, positions snapped to its grid")
      .input<OccupancyMap>("occupancy", "the map")
      .input<VoxelEditSet>("voxel_edits", "the edits, in the map's frame")
      .output<OccupancyMap>("occupancy", "the edited map")
      .param(ParamSpec::boolean("strict", true)
                 .describe("removing or moving a voxel that is not occupied is an error (false: skipped)"))
      .describe("Snaps to the voxel containing each position at the map's own resolution (edit before "
                "occupancy.pad for 5 cm voxels). Added voxels get the clamping maximum, removed ones the "
                "clamping minimum. Reports <op>_edits and <op>_voxels per op, and skipped.");
}

EditNode::EditNode(const Params& p) { strict_ = p.get<bool>("strict"); }

void EditNode::run(Context& ctx) {
  auto in = ctx.input<OccupancyMap>("occupancy");
  auto edits = ctx.input<VoxelEditSet>("voxel_edits");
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
  publish_map(ctx, std::move(tree), in->frame);
}

}  // namespace cellmap::occupancy
