#include "formats.hpp"
#include "write_mesh_node.hpp"

namespace cellmap::io {

NodeSpec WriteMeshNode::spec() {
  return NodeSpec("io.write_mesh", "Writes a triangle mesh as OBJ, PLY or STL")
      .describe("OBJ keeps the groups as `o` objects and the vertex normals; PLY keeps vertex normals; STL "
                "stores one facet normal per triangle. The file appears only when the whole run succeeds.")
      .input(kMesh, "the mesh to write");
}

void WriteMeshNode::params(ParamBinder& b) {
  b.output_path("path", path_).describe("output file")
      .check([this] { return !resolved_format().empty(); }, [this] {
        return "cannot tell the mesh format from '" + path_.filename().string() + "' (.obj, .ply, .stl); set `format`";
      });
  b.choice("format", format_, "auto", {"auto", "obj", "ply", "stl"}).describe("auto: by extension");
  b.choice("encoding", encoding_, "binary", {"binary", "ascii"}).describe("PLY and STL; not read for OBJ")
      .when([this] { return resolved_format() != "obj"; });
}

std::string WriteMeshNode::resolved_format() const {
  return resolve_format(path_, format_, {"obj", "ply", "stl"});
}

void WriteMeshNode::initialize() { format_ = resolved_format(); }

void WriteMeshNode::run(Context& ctx) {
  const auto mesh = ctx.input(kMesh);
  write_mesh_file(*mesh, ctx.stage_file(path_), format_, encoding_, path_);
  ctx.metric("vertices", static_cast<std::int64_t>(mesh->vertices.size()));
  ctx.metric("triangles", static_cast<std::int64_t>(mesh->triangles.size()));
}

}  // namespace cellmap::io
