#include "read_edits_node.hpp"

#include "edits.hpp"

namespace cellmap::occupancy {

NodeSpec ReadEditsNode::spec() {
  return NodeSpec("occupancy.read_edits", "Reads a voxel edit file (YAML or JSON) the headset sends back")
      .input(kRobot, "the robot (robot.model): the file's frame must be its base frame, "
                     "and a file naming no frame is in it")
      .output(kVoxelEdits, "the edits, in file order")
      .describe("Ops: add/remove (at), move (from, to), fill_box/clear_box (min, max); positions in metres in "
                "the file's frame. Errors name file:line:col and the edit.");
}

void ReadEditsNode::params(ParamBinder& b) {
  b.input_path("path", path_).make_required().role(Role::EditsFile).describe("the edit file (.yaml, .yml or .json)");
}

void ReadEditsNode::run(Context& ctx) {
  std::optional<std::string> base;
  if (auto robot = ctx.input(kRobot)) base = robot->base_frame;
  auto set = std::make_shared<VoxelEditSet>(read_edits(path_, base));
  ctx.metric("edits", std::int64_t(set->edits.size()));
  ctx.output(kVoxelEdits, std::move(set));
}

}  // namespace cellmap::occupancy
