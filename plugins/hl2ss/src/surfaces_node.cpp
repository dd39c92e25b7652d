#include "surfaces_node.hpp"

namespace cellmap::hl2ss {

NodeSpec SurfacesNode::spec() {
  return NodeSpec("hl2ss.surfaces", "Fetch a HoloLens 2's spatial-mapping mesh over hl2ss (port 3813)")
      .describe(
          "Sets the observed volume (a box), lists the surfaces the device has mapped in it and fetches every "
          "one's mesh, SNORM16 positions with their scale and pose, into one mesh in the device's world frame (y "
          "up, metres), one group per surface. A surface the device could not compute now is left out.")
      .output(kMesh, "the surfaces, world frame");
}

void SurfacesNode::params(ParamBinder& b) {
  b.string("host", at_.host, "127.0.0.1").describe("the headset's address or name");
  b.integer("port", at_.port, kSpatialMappingPort).range(1, 65535).describe("hl2ss's spatial-mapping port");
  b.real("timeout", [this](double v) { at_.timeout = Seconds(v); }, 5).range(0.05, 600).with_unit("s")
      .describe("the longest wait for any reply");
  b.vector("center", volume_.center, {0, 0, 0}, 3).range(-1000, 1000).with_unit("m")
      .describe("centre of the observed box, world frame");
  b.vector("extents", volume_.extents, {8, 8, 8}, 3).range(0.01, 1000).with_unit("m").describe("the box's edges");
  b.real("triangles_per_m3", triangles_per_m3_, 1000).range(1, 1e6).describe("the mesh's detail the device is asked for");
}

void SurfacesNode::run(Context& ctx) {
  auto mesh = fetch_surfaces(at_, volume_, triangles_per_m3_);
  ctx.metric("surfaces", static_cast<std::int64_t>(mesh->group_names.size()));
  ctx.metric("triangles", static_cast<std::int64_t>(mesh->triangles.size()));
  ctx.output(kMesh, std::move(mesh));
}

}  // namespace cellmap::hl2ss
