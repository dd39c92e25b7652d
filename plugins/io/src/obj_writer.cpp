#include "file_buffer.hpp"
#include "formats.hpp"
#include "numbers.hpp"

namespace cellmap::io {

void write_obj(const TriangleMesh& mesh, const std::filesystem::path& path) {
  mesh.check_consistent(path.string());
  OutFile out(path);
  std::string s = "# written by cellmap io\n";
  auto flush = [&] {
    if (s.size() > (1 << 20)) { out.write(s); s.clear(); }
  };
  for (const auto& v : mesh.vertices) {
    s += "v ";
    append_float(s, v.x()); s += ' ';
    append_float(s, v.y()); s += ' ';
    append_float(s, v.z()); s += '\n';
    flush();
  }
  for (const auto& n : mesh.vertex_normals) {
    s += "vn ";
    append_float(s, n.x()); s += ' ';
    append_float(s, n.y()); s += ' ';
    append_float(s, n.z()); s += '\n';
    flush();
  }
  const bool normals = !mesh.vertex_normals.empty();
  const bool groups = !mesh.triangle_group.empty();
  // An `o` line wherever the group changes keeps the triangle order; readers merge repeated names.
  long current = -1;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (groups && static_cast<long>(mesh.triangle_group[i]) != current) {
      current = mesh.triangle_group[i];
      s += "o ";
      s += current < static_cast<long>(mesh.group_names.size()) ? mesh.group_names[current] : "group";
      s += '\n';
    }
    s += 'f';
    for (auto v : mesh.triangles[i]) {
      s += ' ';
      append_uint(s, v + 1);
      if (normals) { s += "//"; append_uint(s, v + 1); }
    }
    s += '\n';
    flush();
  }
  out.write(s);
  out.close();
}

}  // namespace cellmap::io
