#include "zone_boxes_node.hpp"

#include "zone_boxes.hpp"

namespace example {

cellmap::NodeSpec ZoneBoxesNode::spec() {
  return cellmap::NodeSpec("example.zone_boxes", "Count the box zones of a zone file and their volume")
      .figure("volume", "box volume", "m³");
}

void ZoneBoxesNode::params(cellmap::ParamBinder& b) {
  b.input_path("path", path_).make_required().role(cellmap::Role::ZonesFile).describe("a zone file");
}

void ZoneBoxesNode::run(cellmap::Context& ctx) {
  double volume = 0;
  const auto boxes = read_zone_boxes(path_.string());
  for (const auto& z : boxes) volume += z.size.prod();
  ctx.metric("boxes", static_cast<std::int64_t>(boxes.size()));
  ctx.metric("volume", volume);
}

}  // namespace example
