#include "clear_self_node.hpp"

#include "cellmap/types/occupancy.hpp"
#include "cellmap/kit/robot_volume.hpp"

namespace cellmap::robot {

NodeSpec ClearSelfNode::spec() {
  return NodeSpec("robot.clear_self", "Frees the map's occupied voxels that meet the robot's own shapes")
      .describe(
          "After padding and edits, an occupied voxel inside the robot puts the planner's start state in "
          "collision (a table's padding grows up into the base). Every occupied voxel (at the tree's finest "
          "resolution) that meets a link shape of `robot` grown by self_padding is set free. Each voxel is tested "
          "at samples³ points with the shapes grown by a further half diagonal of the sample spacing, so no "
          "voxel that meets the grown shapes stays occupied (a voxel up to that much farther may be freed too). "
          "Metrics: voxels_inside (occupied voxels meeting the grown shapes before), voxels_cleared.")
      .input(kOccupancy, "the map, in the robot's base frame")
      .input(kRobot, "the posed robot (robot.model), base frame")
      .output(kOccupancyOut, "the map with the robot's volume free")
;
}

void ClearSelfNode::params(ParamBinder& b) {
  b.real("self_padding", padding_, 0.02).range(0, 0.5).with_unit("m")
      .describe("the shapes are grown by this before the test");
  b.integer("samples", samples_, 5).range(2, 16).describe("test points per voxel axis");
}

void ClearSelfNode::run(Context& ctx) {
  const auto in = ctx.input(kOccupancy);
  const auto robot = ctx.input(kRobot);
  if (!in->tree) throw Error("robot.clear_self: input 'occupancy' holds no tree");
  if (!robot->base_frame.empty() && in->frame != robot->base_frame)
    throw Error("robot.clear_self: the map is in frame '" + in->frame + "', the robot in '" + robot->base_frame +
                "': transform the map into the robot's base frame first");
  const auto found = kit::robot_voxels(*in->tree, *robot, padding_, samples_);
  const auto& keys = found.conservative;
  ctx.metric("voxels_inside", static_cast<std::int64_t>(found.meeting.size()));
  auto tree = std::make_shared<octomap::OcTree>(*in->tree);
  const float free_value = tree->getClampingThresMinLog();
  for (const auto& k : keys) tree->setNodeValue(k, free_value);
  ctx.metric("voxels_cleared", static_cast<std::int64_t>(keys.size()));
  auto out = std::make_shared<OccupancyMap>();
  out->tree = std::move(tree);
  out->frame = in->frame;
  ctx.output(kOccupancyOut, std::move(out));
}

}  // namespace cellmap::robot
