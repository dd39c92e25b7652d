#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "cloud_builder.hpp"
#include "formats.hpp"
#include "ply_header.hpp"

namespace cellmap::io {
namespace {

struct VertexRoles {
  int xyz[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};
  int rgb[3] = {-1, -1, -1};
  bool rgb_real = false;  // float colours are 0..1
  bool has(const int (&r)[3]) const { return r[0] >= 0 && r[1] >= 0 && r[2] >= 0; }
};

int scalar_prop(const PlyElement& e, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    const int i = e.find(n);
    if (i >= 0 && !e.props[i].list) return i;
  }
  return -1;
}

VertexRoles vertex_roles(const std::string& file, const PlyElement& v) {
  VertexRoles r;
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    r.xyz[a] = scalar_prop(v, {axes[a]});
    if (r.xyz[a] < 0) fail(file, fmt::format("vertex element has no scalar property '{}'", axes[a]));
  }
  r.normal[0] = scalar_prop(v, {"nx", "normal_x"});
  r.normal[1] = scalar_prop(v, {"ny", "normal_y"});
  r.normal[2] = scalar_prop(v, {"nz", "normal_z"});
  r.rgb[0] = scalar_prop(v, {"red", "diffuse_red", "r"});
  r.rgb[1] = scalar_prop(v, {"green", "diffuse_green", "g"});
  r.rgb[2] = scalar_prop(v, {"blue", "diffuse_blue", "b"});
  if (r.has(r.rgb)) {
    const Scalar t = v.props[r.rgb[0]].type;
    r.rgb_real = t == Scalar::F4 || t == Scalar::F8;
  }
  return r;
}

std::uint32_t pack_rgb(const PlyInstance& in, const VertexRoles& r) {
  std::uint32_t c = 0;
  for (int k = 0; k < 3; ++k) {
    double v = in.scalars[r.rgb[k]];
    if (r.rgb_real) v *= 255.0;
    const auto b = static_cast<std::uint32_t>(std::clamp(std::lround(v), 0l, 255l));
    c = (c << 8) | b;
  }
  return c;
}

}  // namespace

CloudReadResult read_ply_cloud(const std::filesystem::path& path, const CloudReadOptions& options) {
  FileBuffer f(path);
  const PlyHeader h = parse_ply_header(f);
  const int vi = h.find("vertex");
  if (vi < 0) fail(f.name(), "PLY has no vertex element");
  const VertexRoles r = vertex_roles(f.name(), h.elements[vi]);
  const bool normals = r.has(r.normal), colors = r.has(r.rgb);
  PlyBody body(f, h);
  const std::size_t most = f.size() - h.data_offset;  // every vertex takes at least one byte
  CloudBuilder b(f.name(), options, normals, colors, std::min<std::uint64_t>(h.elements[vi].count, most));
  PlyInstance in;
  for (const PlyElement& e : h.elements) {
    if (&e != &h.elements[vi]) { body.skip(e); continue; }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      body.read(e, i, in, false);
      const auto& s = in.scalars;
      if (!b.keep(float(s[r.xyz[0]]), float(s[r.xyz[1]]), float(s[r.xyz[2]]), i, 0)) continue;
      if (normals) b.normal(float(s[r.normal[0]]), float(s[r.normal[1]]), float(s[r.normal[2]]));
      if (colors) b.color(pack_rgb(in, r));
    }
  }
  return b.finish("ply", h.encoding_name);
}

MeshReadResult read_ply_mesh(const std::filesystem::path& path) {
  FileBuffer f(path);
  const std::string& file = f.name();
  const PlyHeader h = parse_ply_header(f);
  const int vi = h.find("vertex");
  if (vi < 0) fail(file, "PLY has no vertex element");
  const VertexRoles r = vertex_roles(file, h.elements[vi]);
  const int fi = h.find("face");
  int idx = -1;
  if (fi >= 0) {
    const PlyElement& fe = h.elements[fi];
    for (const char* n : {"vertex_indices", "vertex_index"}) {
      const int k = fe.find(n);
      if (k >= 0 && fe.props[k].list) { idx = k; break; }
    }
    if (idx < 0) fail(file, "face element has no vertex_indices list");
  }
  if (fi >= 0 && fi < vi) fail(file, "face element comes before the vertex element");
  auto mesh = std::make_shared<TriangleMesh>();
  const bool normals = r.has(r.normal);
  PlyBody body(f, h);
  PlyInstance in;
  for (int ei = 0; ei < static_cast<int>(h.elements.size()); ++ei) {
    const PlyElement& e = h.elements[ei];
    if (ei == vi) {
      mesh->vertices.reserve(std::min<std::uint64_t>(e.count, f.size()));
      for (std::uint64_t i = 0; i < e.count; ++i) {
        body.read(e, i, in, false);
        const auto& s = in.scalars;
        const Eigen::Vector3f p{float(s[r.xyz[0]]), float(s[r.xyz[1]]), float(s[r.xyz[2]])};
        if (!p.allFinite()) fail(file, fmt::format("vertex {} has a non-finite coordinate", i));
        mesh->vertices.push_back(p);
        if (normals) mesh->vertex_normals.emplace_back(float(s[r.normal[0]]), float(s[r.normal[1]]), float(s[r.normal[2]]));
      }
    } else if (ei == fi) {
      for (std::uint64_t i = 0; i < e.count; ++i) {
        body.read(e, i, in, true);
        const auto& l = in.lists[idx];
        if (l.size() < 3) fail(file, fmt::format("face {} has {} vertices", i, l.size()));
        std::uint32_t v[64];
        if (l.size() > 64) fail(file, fmt::format("face {} has {} vertices, more than 64", i, l.size()));
        for (std::size_t k = 0; k < l.size(); ++k) {
          if (l[k] < 0 || l[k] >= static_cast<double>(mesh->vertices.size()))
            fail(file, fmt::format("face {} refers to vertex {} of {}", i, l[k], mesh->vertices.size()));
          v[k] = static_cast<std::uint32_t>(l[k]);
        }
        for (std::size_t k = 1; k + 1 < l.size(); ++k) mesh->triangles.push_back({v[0], v[k], v[k + 1]});
      }
    } else {
      body.skip(e);
    }
  }
  require_faces(*mesh, file);
  return {mesh, "ply", h.encoding_name};
}

}  // namespace cellmap::io
