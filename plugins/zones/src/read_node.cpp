#include "read_node.hpp"

#include "zone_file.hpp"

namespace cellmap::zones {

NodeSpec ReadNode::spec() {
  return NodeSpec("zones.read", "Reads a zone file (YAML): named safety zones, validated with located errors")
      .input(kRobot, "the robot (robot.model): the file's frame must be its base frame, "
                     "and a file naming no frame is in it")
      .output(kZones, "the zones, in file order")
      .describe("Shapes box, cylinder, sphere, convex prism, half_space; kinds keep_out, reduced_speed, "
                "allowed_contact, monitoring. See plugins/zones/README.md for the schema.");
}
void ReadNode::params(ParamBinder& b) {
  b.input_path("path", path_).make_required().role(Role::ZonesFile).describe("the zone file");
}
void ReadNode::run(Context& ctx) {
  std::optional<std::string> base;
  if (auto robot = ctx.input(kRobot)) base = robot->base_frame;
  auto set = std::make_shared<ZoneSet>(read_zones(path_, base));
  ctx.metric("zones", std::int64_t(set->zones.size()));
  ctx.output(kZones, std::move(set));
}

}  // namespace cellmap::zones
