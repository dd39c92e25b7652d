#include "voxels_node.hpp"

#include <octomap/OcTree.h>

#include <spdlog/spdlog.h>

#include <fstream>

#include "cellmap/kit/robot_shapes.hpp"
#include "robot_inside.hpp"

namespace cellmap::eval {

NodeSpec VoxelsNode::spec() {
  NodeSpec s("eval.voxels", "False-positive / false-negative voxels of an occupancy map against ground-truth objects");
  s.describe(
       "Counts, per object and in total, the map's occupied voxels that no object fills (false positives, given to "
       "the nearest evaluated object within margin) and the voxels an object fills that the map does not mark "
       "occupied (false negatives), as the paper's Table V. A false negative no path through space free in the "
       "map and in truth can reach (behind occupied voxels, inside the object, under a table top) is counted as "
       "hidden, apart from a reachable one. Ground truth comes from `objects` (sim.cell's output) or objects_file.")
      .input(kMap, "the occupancy map, in the objects' frame (the robot's base frame)")
      .input(kObjects, "ground-truth objects as zones (sim.cell `objects`)")
      .input(kRobot, "the posed robot (robot.model), base frame: counts the occupied "
                     "voxels with a point inside its true shapes (robot_inside), by "
                     "ray parity, a test apart from robot.clear_self's; and those in the arm links' bounds "
                     "grown by robot_margin, inside neither it nor object_margin of an object (robot_near)")
      .output(kMetrics, "the counts, for a report node");
  return s;
}

void VoxelsNode::params(ParamBinder& b) {
  b.input_path("objects_file", objects_file_).make_optional().describe("ground-truth objects YAML (sim.cell's gt_objects); instead of the `objects` input");
  b.string_list("evaluate", params_.evaluate, {}).describe("names of the objects to count; empty: all but floor and walls");
  b.real("margin", params_.margin, 0.1).range(0, 10).with_unit("m").describe("how far from an object's box a false positive still belongs to it");
  b.integer("samples", params_.samples, 4).range(1, 16).describe("samples per voxel axis to decide whether an object fills a voxel");
  b.real("min_overlap", params_.min_overlap, 0.0).range(0, 0.999).describe("fraction of a voxel an object must fill (strictly more) to count as truly occupied");
  b.real("robot_margin", robot_margin_, 0.1).range(0, 1).with_unit("m")
      .describe("robot_near counts the occupied voxels inside neither the robot nor near an object (object_margin) "
                "within the bounds of the links not held to the base, grown by this");
  b.real("object_margin", object_margin_, 0.075).range(0, 1).with_unit("m")
      .describe("robot_near leaves out voxels whose centre is this (and half a voxel's diagonal) near an object: "
                "the planner's leaf and one padding level");
  b.output_path("csv", csv_).make_optional().describe("per-object table CSV; unset: not written");
}

void VoxelsNode::run(Context& ctx) {
  const auto map = ctx.input(kMap);
  const auto zones = ctx.input(kObjects);
  if (!map->tree) throw Error("eval.voxels: input 'map' holds no tree");
  if (zones && objects_file_) throw Error("eval.voxels: give the ground truth either as the `objects` input or as objects_file, not both");
  if (!zones && !objects_file_) throw Error("eval.voxels: no ground truth: wire `objects` or set objects_file");
  std::string frame;
  const auto objects = zones ? objects_from_zones(*zones) : read_objects_yaml(*objects_file_, &frame);
  if (zones) frame = zones->frame;
  if (!frame.empty() && frame != map->frame)
    ctx.log().warn("map is in frame '{}', ground truth in '{}': counts assume they are the same", map->frame, frame);
  const VoxelReport r = evaluate_voxels(*map->tree, objects, params_);

  auto report = std::make_shared<MetricReport>();
  auto put = [&](const std::string& name, std::int64_t v) {
    ctx.metric(name, v);
    report->values.emplace_back(name, MetricValue(v));
  };
  auto counts = [&](const std::string& prefix, const VoxelCounts& c) {
    put(prefix + "truth", static_cast<std::int64_t>(c.truth));
    put(prefix + "fp", static_cast<std::int64_t>(c.fp));
    put(prefix + "fn", static_cast<std::int64_t>(c.fn));
    put(prefix + "fn_reachable", static_cast<std::int64_t>(c.fn_reachable));
    put(prefix + "fn_hidden", static_cast<std::int64_t>(c.fn_hidden));
    put(prefix + "fn_unknown", static_cast<std::int64_t>(c.fn_unknown));
  };
  counts("", r.total);
  put("fp_elsewhere", static_cast<std::int64_t>(r.fp_elsewhere));
  for (const auto& c : r.objects) counts(c.name + ".", c);
  ctx.metric("resolution", r.resolution);
  if (const auto robot = ctx.input(kRobot)) {
    const RobotInsideOracle oracle(*robot);
    // Voxels inside the robot: what puts a planner's start state in collision.
    put("robot_inside", static_cast<std::int64_t>(voxels_inside_robot(*map->tree, oracle, params_.samples)));
    RobotModel arm;
    for (const auto& l : robot->links)
      if (!l.on_base) arm.links.push_back(l);
    put("robot_near", static_cast<std::int64_t>(voxels_near_robot(
                          *map->tree, oracle, kit::robot_bounds(arm), objects, robot_margin_, object_margin_,
                          params_.samples)));
  }
  if (!csv_.empty()) {
    std::ofstream out(ctx.stage_file(csv_));
    out << "object,truth,fp,fn,fn_reachable,fn_hidden,fn_unknown\n";
    for (const auto* c : {&r.total}) out << c->name << "," << c->truth << "," << c->fp << "," << c->fn << "," << c->fn_reachable << "," << c->fn_hidden << "," << c->fn_unknown << "\n";
    for (const auto& c : r.objects)
      out << c.name << "," << c.truth << "," << c.fp << "," << c.fn << "," << c.fn_reachable << "," << c.fn_hidden << "," << c.fn_unknown << "\n";
    if (!out) throw Error(csv_ + ": write failed");
  }
  ctx.output(kMetrics, report);
}

}  // namespace cellmap::eval
