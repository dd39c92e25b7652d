#include "clear_self_node.hpp"

#include <spdlog/spdlog.h>

#include "attached_parts.hpp"
#include "cellmap/kit/robot_volume.hpp"
#include "cellmap/types/edits.hpp"
#include "cellmap/types/occupancy.hpp"

namespace cellmap::robot {
namespace {
// A set within this of the base's own links (grown by the padding and a voxel) is a mount, a cable duct or a
// neighbour the base stands against, not something the arm carries.
constexpr double kBaseMargin = 0.05;
// What a user's edit added lies within this of where the edit put it: snapped to the planner's leaf, then padded.
constexpr double kEditMargin = 0.1;

std::vector<Eigen::AlignedBox3d> added_by(const VoxelEditSet& edits) {
  std::vector<Eigen::AlignedBox3d> out;
  const Eigen::Vector3d m = Eigen::Vector3d::Constant(kEditMargin);
  for (const auto& e : edits.edits) {
    if (e.op == VoxelEdit::Op::Add) out.emplace_back(e.a - m, e.a + m);
    if (e.op == VoxelEdit::Op::Move) out.emplace_back(e.b - m, e.b + m);
    if (e.op == VoxelEdit::Op::FillBox) out.emplace_back(e.a.cwiseMin(e.b) - m, e.a.cwiseMax(e.b) + m);
  }
  return out;
}
}  // namespace

NodeSpec ClearSelfNode::spec() {
  return NodeSpec("robot.clear_self",
                  "Frees the map's occupied voxels that meet the robot's own shapes, and what moves with its arm")
      .describe(
          "After padding and edits, an occupied voxel inside the robot puts the planner's start state in "
          "collision (a table's padding grows up into the base). Every occupied voxel (at the tree's finest "
          "resolution) that meets a link shape of `robot` grown by self_padding is set free. Each voxel is tested "
          "at samples³ points with the shapes grown by a further half diagonal of the sample spacing, so no "
          "voxel that meets the grown shapes stays occupied (a voxel up to that much farther may be freed too). "
          "Then what moves with the arm (`attached`): a set of occupied voxels, 26-connected, that adjoins a "
          "voxel freed for a link not held to the base, whose box's diagonal is within attached_extent, and that "
          "comes near neither the base's links nor the reach crop nor what the user's edits added or cut. "
          "Metrics: voxels_inside (occupied voxels meeting the grown shapes before), voxels_cleared, "
          "attached_parts, attached_voxels.")
      .input(kOccupancy, "the map, in the robot's base frame")
      .input(kRobot, "the posed robot (robot.model), base frame")
      .input(kEdits, "the user's voxel edits (occupancy.read_edits): what they added is never freed as attached")
      .input(kSensed, "the map before edits and zones: what they cut off something is never freed as attached")
      .output(kOccupancyOut, "the map with the robot's volume and what moves with its arm free");
}

void ClearSelfNode::params(ParamBinder& b) {
  b.real("self_padding", padding_, 0.02).range(0, 0.5).with_unit("m")
      .describe("the shapes are grown by this before the test");
  b.integer("samples", samples_, 5).range(2, 16).describe("test points per voxel axis");
  b.choice("attached", attached_, "free",
           {{"free", Attached::Free}, {"warn", Attached::Warn}, {"keep", Attached::Keep}})
      .describe("what touches the arm and nothing else moves with it (its leftover points, a tool the URDF lacks): "
                "free frees it and says so, warn keeps it with a warning, keep keeps it silently");
  b.real("attached_extent", attached_extent_, 0.5).range(0.05, 2).with_unit("m")
      .describe("a set of such voxels whose box's diagonal is longer than this is part of the cell, not of the robot");
  b.real("reach", reach_, 0).range(0, 10).with_unit("m")
      .describe("the radius about the base the map was cropped to (0: not cropped): a set reaching it may be "
                "the end of something longer, and stays");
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
  AttachedLimits limits;
  limits.padding = padding_;
  limits.max_extent = attached_extent_;
  limits.base_margin = padding_ + kBaseMargin + tree->getResolution();
  limits.reach = reach_;
  if (const auto edits = ctx.input(kEdits)) {
    if (!edits->frame.empty() && edits->frame != in->frame)
      throw Error("robot.clear_self: the voxel edits are in frame '" + edits->frame + "', the map in '" + in->frame +
                  "'");
    limits.user = added_by(*edits);
  }
  const auto sensed = ctx.input(kSensed);
  if (sensed && sensed->tree) {
    if (!sensed->frame.empty() && sensed->frame != in->frame)
      throw Error("robot.clear_self: the sensed map is in frame '" + sensed->frame + "', the map in '" + in->frame +
                  "'");
    limits.sensed = sensed->tree.get();
  }
  const auto parts = attached_parts(*tree, keys, *robot, limits);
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
