#include <octomap/OcTree.h>

#include "apply_zones_node.hpp"
#include "publish_map.hpp"
#include "zone_clear.hpp"

namespace cellmap::occupancy {

NodeSpec ApplyZonesNode::spec() {
  return NodeSpec("occupancy.apply_zones", "Clears the voxels inside allowed-contact zones")
      .input(kOccupancy, "the map")
      .input(kZones, "zones in the map's frame (zones.read)")
      .output(kOccupancyOut, "the map with those voxels free")
      .describe("A voxel is cleared when its centre lies in the zone. Reports zones (applied) and cleared "
                "(finest voxels).");
}

void ApplyZonesNode::params(ParamBinder& b) {
  b.string_list("kinds", [this](const std::vector<std::string>& names) {
     for (const auto& n : names) {
       bool known = false;
       for (auto k : {Zone::Kind::KeepOut, Zone::Kind::ReducedSpeed, Zone::Kind::AllowedContact, Zone::Kind::Monitoring})
         if (to_string(k) == n) {
           kinds_.insert(k);
           known = true;
         }
       if (!known) throw Error("unknown zone kind '" + n + "'");
     }
   }, {"allowed_contact"})
      .describe("zone kinds whose voxels are cleared: keep_out, reduced_speed, allowed_contact, monitoring");
}

void ApplyZonesNode::run(Context& ctx) {
  auto in = ctx.input(kOccupancy);
  auto zones = ctx.input(kZones);
  if (!in->tree) throw Error("occupancy.apply_zones: the input map has no tree");
  ClearStats st;
  const auto cells = zone_cells(*in->tree, *zones, in->frame, kinds_, &st);
  ctx.metric("zones", std::int64_t(st.zones));
  ctx.metric("cleared", std::int64_t(st.cleared));
  // A map no zone touches goes on as it is: copying its tree was most of this node's time on the demo cell.
  if (cells.empty()) return publish_map(ctx, kOccupancyOut, in->tree, in->frame);
  auto tree = std::make_shared<octomap::OcTree>(*in->tree);
  clear_cells(*tree, cells);
  publish_map(ctx, kOccupancyOut, std::move(tree), in->frame);
}

}  // namespace cellmap::occupancy
