#include "export_moveit_node.hpp"

#include "stage_text.hpp"
#include "zone_file.hpp"

namespace cellmap::zones {

NodeSpec ExportMoveitNode::spec() {
  return NodeSpec("zones.export_moveit", "Keep-out zones as MoveIt collision objects (.scene) and all zones as controller YAML")
      .input(kZones, "zones in the robot base frame (the planning frame)")
      .describe("Prisms become closed meshes. Load the scene in RViz's MoveIt panel (Scene Objects > Import) "
                "or with PlanningScene::loadGeometryFromStream. Reports objects and zones.");
}
void ExportMoveitNode::params(ParamBinder& b) {
  b.output_path("scene", scene_path_, "zones.scene").describe("MoveIt planning-scene text file");
  b.output_path("controller", controller_path_, "zones_controller.yaml")
      .describe("every zone with kind, shape, pose, parameters and bounding box, for a controller");
  b.string("scene_name", scene_name_, "cellmap_zones").describe("the scene's name line")
      .check([this] { return !scene_name_.empty() && scene_name_.find('\n') == std::string::npos; },
             "scene_name must be one non-empty line");
  b.string("frame", frame_, "").make_optional()
      .describe("the planning frame the zones must be in; unset: the zones' own (zones.read with the robot wired: "
                "its base frame)");
  b.real("half_space_size", opt_.half_space_size, 10.0).range(0.1, 1000).with_unit("m")
      .describe("side of the box that stands for a half-space");
  b.real("half_space_thickness", opt_.half_space_thickness, 0.1).range(0.001, 100).with_unit("m")
      .describe("depth of that box into the half-space");
}
void ExportMoveitNode::run(Context& ctx) {
  auto set = ctx.input(kZones);
  const std::string frame = frame_ ? *frame_ : set->frame;
  if (set->frame != frame)
    throw Error("zones.export_moveit: zones are in frame '" + set->frame + "', the planning frame is '" + frame + "'");
  for (const Zone& z : set->zones)
    if (!z.frame.empty() && z.frame != frame)
      throw Error("zones.export_moveit: zone '" + z.name + "' is in frame '" + z.frame + "', expected '" + frame + "'");
  const Scene scene = scene_from_zones(*set, scene_name_, opt_);
  write_staged(ctx, scene_path_, scene_to_text(scene));
  write_staged(ctx, controller_path_, zones_to_yaml(*set, true));
  ctx.metric("objects", std::int64_t(scene.objects.size()));
  ctx.metric("zones", std::int64_t(set->zones.size()));
}

}  // namespace cellmap::zones
