#include <fmt/format.h>

#include <unordered_map>

#include "cloud_builder.hpp"
#include "file_buffer.hpp"
#include "formats.hpp"
#include "numbers.hpp"
#include "obj_reader.hpp"

namespace cellmap::io {
namespace {

// One "v", "v/vt", "v//vn" or "v/vt/vn" reference, resolved to 0-based indices (-1: absent).
struct Corner {
  long v = -1, vt = -1, vn = -1;
};

long resolve(const std::string& file, int line, std::string_view tok, std::size_t defined, const char* what) {
  std::int64_t i = 0;
  if (!parse_int(tok, i)) fail_line(file, line, fmt::format("bad {} index '{}'", what, tok));
  // Negative indices count back from the last one defined so far.
  const std::int64_t r = i < 0 ? static_cast<std::int64_t>(defined) + i : i - 1;
  if (i == 0 || r < 0 || r >= static_cast<std::int64_t>(defined))
    fail_line(file, line, fmt::format("face refers to {} {}, but {} are defined so far", what, i, defined));
  return static_cast<long>(r);
}

Corner corner(const std::string& file, int line, std::string_view tok, const ObjData& d) {
  Corner c;
  const std::size_t s1 = tok.find('/');
  c.v = resolve(file, line, tok.substr(0, s1), d.vertices.size(), "vertex");
  if (s1 == std::string_view::npos) return c;
  const std::string_view rest = tok.substr(s1 + 1);
  const std::size_t s2 = rest.find('/');
  const std::string_view vt = rest.substr(0, s2);
  if (!vt.empty()) c.vt = resolve(file, line, vt, d.texcoords, "texture coordinate");
  if (s2 != std::string_view::npos) {
    const std::string_view vn = rest.substr(s2 + 1);
    if (!vn.empty()) c.vn = resolve(file, line, vn, d.normals.size(), "normal");
  }
  return c;
}

Eigen::Vector3f triple(const std::string& file, int line, Tokens& t, bool finite, const char* what) {
  Eigen::Vector3f v;
  std::string_view tok;
  for (int a = 0; a < 3; ++a) {
    if (!t.next(tok)) fail_line(file, line, fmt::format("{} needs 3 coordinates, got {}", what, a));
    if (!parse_float(tok, v[a])) fail_line(file, line, fmt::format("cannot read '{}' as a {} coordinate", tok.substr(0, 40), what));
  }
  if (finite && !v.allFinite()) fail_line(file, line, fmt::format("{} has a non-finite coordinate", what));
  return v;
}

}  // namespace

ObjData parse_obj(const FileBuffer& f, bool faces, bool finite) {
  const std::string& file = f.name();
  ObjData d;
  d.vertex_line.clear();
  std::unordered_map<std::string, std::uint32_t> group_index;
  long current = -1;
  std::vector<long> tri_group;
  std::vector<Corner> poly;
  std::vector<char> assigned;
  bool face_normals = false;

  LineCursor lines(f.data(), f.data() + f.size());
  std::string_view line;
  while (lines.next(line)) {
    const int n = lines.line_no();
    Tokens t(line);
    std::string_view key;
    if (!t.next(key) || key[0] == '#') continue;
    if (key == "v") {
      d.vertices.push_back(triple(file, n, t, finite, "vertex"));
      d.vertex_line.push_back(n);
    } else if (key == "vn") {
      d.normals.push_back(triple(file, n, t, false, "normal"));
    } else if (key == "vt") {
      ++d.texcoords;
    } else if (key == "o" || key == "g") {
      std::string name(trim(t.rest()));
      if (name.empty()) name = "default";
      auto it = group_index.emplace(name, static_cast<std::uint32_t>(d.group_names.size()));
      if (it.second) d.group_names.push_back(name);
      current = it.first->second;
    } else if (key == "f" && faces) {
      poly.clear();
      for (std::string_view tok; t.next(tok);) poly.push_back(corner(file, n, tok, d));
      if (poly.size() < 3) fail_line(file, n, fmt::format("face has {} vertices, needs at least 3", poly.size()));
      assigned.resize(d.vertices.size(), 0);
      d.vertex_normals.resize(d.vertices.size(), Eigen::Vector3f::Zero());
      for (const Corner& c : poly)
        if (c.vn >= 0) {
          face_normals = true;
          if (!assigned[c.v]) { d.vertex_normals[c.v] = d.normals[c.vn]; assigned[c.v] = 1; }
        }
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
        d.triangles.push_back({static_cast<std::uint32_t>(poly[0].v), static_cast<std::uint32_t>(poly[k].v),
                               static_cast<std::uint32_t>(poly[k + 1].v)});
        tri_group.push_back(current);
      }
    }
    // Other statements (usemtl, mtllib, s, l, p, curves) carry nothing a triangle mesh holds.
  }

  // Per-vertex normals only when every vertex got one; a file with as many vn as v pairs them 1:1.
  assigned.resize(d.vertices.size(), 0);
  bool all = face_normals;
  for (char a : assigned) all = all && a;
  if (all) d.vertex_normals.resize(d.vertices.size());
  else if (!face_normals && !d.normals.empty() && d.normals.size() == d.vertices.size()) d.vertex_normals = d.normals;
  else d.vertex_normals.clear();

  if (!d.group_names.empty()) {
    long fallback = -1;
    d.triangle_group.resize(tri_group.size());
    for (std::size_t i = 0; i < tri_group.size(); ++i) {
      long g = tri_group[i];
      if (g < 0) {
        if (fallback < 0) {
          fallback = static_cast<long>(d.group_names.size());
          d.group_names.push_back("default");
        }
        g = fallback;
      }
      d.triangle_group[i] = static_cast<std::uint32_t>(g);
    }
  }
  return d;
}

MeshReadResult read_obj(const std::filesystem::path& path) {
  FileBuffer f(path);
  ObjData d = parse_obj(f, true, true);
  auto m = std::make_shared<TriangleMesh>();
  m->vertices = std::move(d.vertices);
  m->triangles = std::move(d.triangles);
  m->vertex_normals = std::move(d.vertex_normals);
  m->group_names = std::move(d.group_names);
  m->triangle_group = std::move(d.triangle_group);
  require_faces(*m, f.name());
  return {m, "obj", "ascii"};
}

CloudReadResult read_obj_cloud(const std::filesystem::path& path, const CloudReadOptions& options) {
  FileBuffer f(path);
  const ObjData d = parse_obj(f, false, false);
  const bool normals = d.normals.size() == d.vertices.size() && !d.normals.empty();
  CloudBuilder b(f.name(), options, normals, false, d.vertices.size());
  for (std::size_t i = 0; i < d.vertices.size(); ++i) {
    const auto& p = d.vertices[i];
    if (b.keep(p.x(), p.y(), p.z(), i, d.vertex_line[i]) && normals)
      b.normal(d.normals[i].x(), d.normals[i].y(), d.normals[i].z());
  }
  return b.finish("obj", "ascii");
}

}  // namespace cellmap::io
