#include "clear_self_node.hpp"

#include <spdlog/spdlog.h>

#include "attached_parts.hpp"
#include "cellmap/kit/robot_volume.hpp"
#include "cellmap/types/occupancy.hpp"

namespace cellmap::robot {
namespace {
// A blob within this of the base's own links (grown by the padding) is a mount, a cable duct or a neighbour the
// base stands against, not something the arm carries.
constexpr double kBaseMargin = 0.05;
}  // namespace

NodeSpec ClearSelfNode::spec() {
  return NodeSpec("robot.clear_self", "Frees the map's occupied voxels that meet the robot's own shapes")
      .describe(
          "After padding and edits, an occupied voxel inside the robot puts the planner's start state in "
          "collision (a table's padding grows up into the base). Every occupied voxel (at the tree's finest "
          "resolution) that meets a link shape of `robot` grown by self_padding is set free. Each voxel is tested "
          "at samples³ points with the shapes grown by a further half diagonal of the sample spacing, so no "
          "voxel that meets the grown shapes stays occupied (a voxel up to that much farther may be freed too). "
          "Then the occupied voxels left touching a freed one, 26-connected to nothing else within "
          "attached_extent and not within 5 cm of the base's grown links, are what moves with the arm (`attached`). "
          "Metrics: voxels_inside (occupied voxels meeting the grown shapes before), voxels_cleared, "
          "attached_parts, attached_voxels.")
      .input(kOccupancy, "the map, in the robot's base frame")
      .input(kRobot, "the posed robot (robot.model), base frame")
      .output(kOccupancyOut, "the map with the robot's volume free")
;
}

void ClearSelfNode::params(ParamBinder& b) {
  b.real("self_padding", padding_, 0.02).range(0, 0.5).with_unit("m")
      .describe("the shapes are grown by this before the test");
  b.integer("samples", samples_, 5).range(2, 16).describe("test points per voxel axis");
  b.choice("attached", attached_, "free", {{"free", Attached::Free}, {"warn", Attached::Warn}, {"keep", Attached::Keep}})
      .describe("occupied voxels that touch the robot's arm and nothing else move with it: what is left of its "
                "own points beyond the self filter, a tool or a dress pack the URDF does not hold. free frees them "
                "too and says so, warn keeps them with a warning, keep keeps them silently");
  b.real("attached_extent", attached_extent_, 0.4).range(0.05, 2).with_unit("m")
      .describe("a set of such voxels larger than this on some axis is part of the cell, not of the robot");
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
  const auto parts = attached_parts(*tree, keys, *robot, padding_, attached_extent_, padding_ + kBaseMargin);
  std::size_t voxels = 0;
  for (const auto& p : parts) voxels += p.keys.size();
  ctx.metric("attached_parts", static_cast<std::int64_t>(parts.size()));
  ctx.metric("attached_voxels", static_cast<std::int64_t>(voxels));
  if (!parts.empty() && attached_ == Attached::Free) {
    for (const auto& p : parts)
      for (const auto& k : p.keys) tree->setNodeValue(k, free_value);
    ctx.log().info("robot.clear_self: freed {}", attached_summary(parts, tree->getResolution()));
  } else if (!parts.empty() && attached_ == Attached::Warn) {
    ctx.log().warn("robot.clear_self: kept {} (attached: warn; a planner meets them as soon as the arm moves)",
                   attached_summary(parts, tree->getResolution()));
  }
  auto out = std::make_shared<OccupancyMap>();
  out->tree = std::move(tree);
  out->frame = in->frame;
  ctx.output(kOccupancyOut, std::move(out));
}

}  // namespace cellmap::robot
