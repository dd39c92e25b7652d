#include "formats.hpp"
#include "nodes.hpp"

namespace cellmap::io {

NodeSpec WriteMesh::spec() {
  return NodeSpec("io.write_mesh", "Writes a triangle mesh as OBJ, PLY or STL")
      .describe("OBJ keeps the groups as `o` objects and the vertex normals; PLY keeps vertex normals; STL "
                "stores one facet normal per triangle. The file appears only when the whole run succeeds.")
      .input<TriangleMesh>("mesh", "the mesh to write")
      .param(ParamSpec::output_path("path").describe("output file"))
      .param(ParamSpec::choice("format", "auto", {"auto", "obj", "ply", "stl"}).describe("auto: by extension"))
      .param(ParamSpec::choice("encoding", "binary", {"binary", "ascii"}).describe("PLY and STL; not read for OBJ"));
}

WriteMesh::WriteMesh(const Params& p)
    : path_(p.get<std::filesystem::path>("path")), format_(p.get<std::string>("format")) {
  const std::string f = format_ == "auto" ? extension_of(path_) : format_;
  if (f != "obj" && f != "ply" && f != "stl")
    throw ParamError("path", "cannot tell the mesh format from '" + path_.filename().string() +
                                 "' (.obj, .ply, .stl); set `format`");
  if (f != "obj") encoding_ = p.get<std::string>("encoding");
  format_ = f;
}

void WriteMesh::run(Context& ctx) {
  const auto mesh = ctx.input<TriangleMesh>("mesh");
  write_mesh_file(*mesh, ctx.stage_file(path_), format_, encoding_, path_);
  ctx.metric("vertices", static_cast<std::int64_t>(mesh->vertices.size()));
  ctx.metric("triangles", static_cast<std::int64_t>(mesh->triangles.size()));
}

}  // namespace cellmap::io
