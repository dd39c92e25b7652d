#include <octomap/OcTree.h>

#include "nodes.hpp"
#include "zone_clear.hpp"

namespace cellmap::occupancy {

NodeSpec ApplyZonesNode::spec() {
  return NodeSpec("occupancy.apply_zones", "Clears the voxels inside allowed-contact zones")
      .input<OccupancyMap>("occupancy", "the map")
      .input<ZoneSet>("zones", "zones in the map's frame (zones.read)")
      .output<OccupancyMap>("occupancy", "the map with those voxels free")
      .param(ParamSpec::string_list("kinds", {"allowed_contact"})
                 .describe("zone kinds whose voxels are cleared: keep_out, reduced_speed, allowed_contact, "
                           "monitoring"))
      .describe("A voxel is cleared when its centre lies in the zone. Reports zones (applied) and cleared "
                "(finest voxels).");
}

ApplyZonesNode::ApplyZonesNode(const Params& p) {
  for (const auto& k : p.get<std::vector<std::string>>("kinds")) {
    if (k == "keep_out") kinds_.insert(Zone::Kind::KeepOut);
    else if (k == "reduced_speed") kinds_.insert(Zone::Kind::ReducedSpeed);
    else if (k == "allowed_contact") kinds_.insert(Zone::Kind::AllowedContact);
    else if (k == "monitoring") kinds_.insert(Zone::Kind::Monitoring);
    else throw ParamError("kinds", "unknown zone kind '" + k + "'");
  }
}

void ApplyZonesNode::run(Context& ctx) {
  auto in = ctx.input<OccupancyMap>("occupancy");
  auto zones = ctx.input<ZoneSet>("zones");
  if (!in->tree) throw Error("occupancy.apply_zones: the input map has no tree");
  ClearStats st;
  const auto cells = zone_cells(*in->tree, *zones, in->frame, kinds_, &st);
  ctx.metric("zones", std::int64_t(st.zones));
  ctx.metric("cleared", std::int64_t(st.cleared));
  // A map no zone touches goes on as it is: copying its tree was most of this node's time on the demo cell.
  if (cells.empty()) return publish_map(ctx, in->tree, in->frame);
  auto tree = std::make_shared<octomap::OcTree>(*in->tree);
  clear_cells(*tree, cells);
  publish_map(ctx, std::move(tree), in->frame);
}

}  // namespace cellmap::occupancy
