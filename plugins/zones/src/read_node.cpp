#include "read_node.hpp"

#include "zone_file.hpp"

namespace cellmap::zones {

NodeSpec ReadNode::spec() {
  return NodeSpec("zones.read", "Reads a zone file (YAML): named safety zones, validated with located errors")
      .optional_input<RobotModel>("robot", "the robot (robot.model): the file's frame must be its base frame, "
                                           "and a file naming no frame is in it")
      .output<ZoneSet>("zones", "the zones, in file order")
      .describe("Shapes box, cylinder, sphere, convex prism, half_space; kinds keep_out, reduced_speed, "
                "allowed_contact, monitoring. See plugins/zones/README.md for the schema.");
}
void ReadNode::params(ParamBinder& b) {
  b.input_path("path", path_).make_required().role(Role::ZonesFile).describe("the zone file");
}
void ReadNode::run(Context& ctx) {
  std::optional<std::string> base;
  if (auto robot = ctx.input<RobotModel>("robot")) base = robot->base_frame;
  auto set = std::make_shared<ZoneSet>(read_zones(path_, base));
  ctx.metric("zones", std::int64_t(set->zones.size()));
  ctx.output("zones", std::move(set));
}

}  // namespace cellmap::zones
