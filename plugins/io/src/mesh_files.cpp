#include <fmt/format.h>

#include "file_buffer.hpp"
#include "formats.hpp"

namespace cellmap::io {

void require_faces(const TriangleMesh& mesh, const std::string& file) {
  if (!mesh.triangles.empty()) return;
  if (mesh.vertices.empty()) fail(file, "no vertices and no faces: not a mesh");
  fail(file, fmt::format("{} vertices but no faces: not a mesh (io.read_cloud reads vertices alone)",
                         mesh.vertices.size()));
}

MeshReadResult read_mesh_file(const std::filesystem::path& path, const std::string& format) {
  std::string f = format;
  if (f == "auto") f = extension_of(path);
  if (f == "obj") return read_obj(path);
  if (f == "ply") return read_ply_mesh(path);
  if (f == "stl") return read_stl(path);
  if (format == "auto")
    fail(path.string(), fmt::format("cannot tell the mesh format from the extension '.{}' (known: .obj, .ply, .stl); "
                                    "set `format`", f));
  fail(path.string(), fmt::format("unknown mesh format '{}'", f));
}

void write_mesh_file(const TriangleMesh& mesh, const std::filesystem::path& path, const std::string& format,
                     const std::string& encoding, const std::filesystem::path& format_hint) {
  std::string f = format;
  if (f == "auto") f = extension_of(format_hint.empty() ? path : format_hint);
  if (f == "obj") return write_obj(mesh, path);
  if (f == "ply") return write_ply_mesh(mesh, path, encoding);
  if (f == "stl") return write_stl(mesh, path, encoding);
  fail((format_hint.empty() ? path : format_hint).string(),
       fmt::format("cannot write meshes as '{}' (obj, ply, stl)", f));
}

}  // namespace cellmap::io
