#include <fmt/format.h>

#include "file_buffer.hpp"
#include "formats.hpp"
#include "read_mesh_node.hpp"

namespace cellmap::io {

NodeSpec ReadMeshNode::spec() {
  return NodeSpec("io.read_mesh", "Reads a triangle mesh from OBJ, PLY or STL")
      .describe("OBJ as the HoloLens Device Portal exports spatial mapping: many `o` objects (kept as groups), "
                "v/vn/f with v, v/vt, v//vn, v/vt/vn and negative indices; polygons are fan-triangulated. PLY "
                "face lists. STL binary or ascii (told apart by size, not by the 'solid' keyword); identical "
                "STL corners are welded into one vertex.")
      .output(kMesh, "the mesh, in file units (metres for HoloLens exports)");
}

void ReadMeshNode::params(ParamBinder& b) {
  b.input_path("path", path_).describe("mesh file");
  b.choice("format", format_, "auto", {"auto", "obj", "ply", "stl"}).describe("auto: by extension");
  b.string("frame", frame_, "map").describe("frame the vertices are in");
}

void ReadMeshNode::run(Context& ctx) {
  MeshReadResult r = read_mesh_file(path_, format_);
  r.mesh->frame = frame_;
  r.mesh->check_consistent(path_.string());
  // Nothing downstream can map a surface of no area, and only this node still knows the file.
  const double area = r.mesh->area();
  if (!(area > 0))
    fail(path_.string(), fmt::format("every one of its {} triangles has zero area (all corners on a line): no surface "
                                     "to map", r.mesh->triangles.size()));
  ctx.metric("vertices", static_cast<std::int64_t>(r.mesh->vertices.size()));
  ctx.metric("triangles", static_cast<std::int64_t>(r.mesh->triangles.size()));
  ctx.metric("groups", static_cast<std::int64_t>(r.mesh->group_names.size()));
  ctx.metric("area_m2", area);
  ctx.metric("format", r.file_type + " " + r.encoding);
  ctx.output(kMesh, std::move(r.mesh));
}

}  // namespace cellmap::io
