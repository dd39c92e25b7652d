#include <fmt/format.h>

#include <cstring>
#include <vector>

#include "file_buffer.hpp"
#include "formats.hpp"
#include "numbers.hpp"

namespace cellmap::io {
namespace {

bool check_encoding(const std::string& file, const std::string& encoding) {
  if (encoding == "binary" || encoding == "binary_little_endian") return true;
  if (encoding == "ascii") return false;
  fail(file, fmt::format("PLY encoding '{}' is neither binary nor ascii", encoding));
}

std::string header(bool binary, std::size_t n, bool normals, bool colors, std::size_t faces, bool mesh) {
  std::string h = fmt::format("ply\nformat {} 1.0\ncomment written by cellmap io\nelement vertex {}\n"
                              "property float x\nproperty float y\nproperty float z\n",
                              binary ? "binary_little_endian" : "ascii", n);
  if (normals) h += "property float nx\nproperty float ny\nproperty float nz\n";
  if (colors) h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (mesh) h += fmt::format("element face {}\nproperty list uchar int vertex_indices\n", faces);
  return h + "end_header\n";
}

// Vertices (with optional normals/colours) in either encoding; colours are 0x00RRGGBB.
void write_vertices(OutFile& out, bool binary, const std::vector<Eigen::Vector3f>& pts,
                    const std::vector<Eigen::Vector3f>& normals, const std::vector<std::uint32_t>& colors) {
  const bool hn = !normals.empty(), hc = !colors.empty();
  std::string s;
  s.reserve(1 << 20);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (binary) {
      char rec[27];
      std::size_t k = 12;
      std::memcpy(rec, pts[i].data(), 12);
      if (hn) { std::memcpy(rec + k, normals[i].data(), 12); k += 12; }
      if (hc) {
        rec[k++] = static_cast<char>((colors[i] >> 16) & 0xff);
        rec[k++] = static_cast<char>((colors[i] >> 8) & 0xff);
        rec[k++] = static_cast<char>(colors[i] & 0xff);
      }
      s.append(rec, k);
    } else {
      for (int a = 0; a < 3; ++a) { if (a) s += ' '; append_float(s, pts[i][a]); }
      if (hn) for (int a = 0; a < 3; ++a) { s += ' '; append_float(s, normals[i][a]); }
      if (hc) for (int sh : {16, 8, 0}) { s += ' '; append_uint(s, (colors[i] >> sh) & 0xff); }
      s += '\n';
    }
    if (s.size() > (1 << 20) - 256) { out.write(s); s.clear(); }
  }
  out.write(s);
}

}  // namespace

void write_ply_cloud(const PointCloud& cloud, const std::filesystem::path& path, const std::string& encoding) {
  cloud.check_consistent(path.string());
  const bool binary = check_encoding(path.string(), encoding);
  OutFile out(path);
  out.write(header(binary, cloud.size(), cloud.has_normals(), cloud.has_colors(), 0, false));
  write_vertices(out, binary, cloud.points, cloud.normals, cloud.colors);
  out.close();
}

void write_ply_mesh(const TriangleMesh& mesh, const std::filesystem::path& path, const std::string& encoding) {
  mesh.check_consistent(path.string());
  const bool binary = check_encoding(path.string(), encoding);
  OutFile out(path);
  out.write(header(binary, mesh.vertices.size(), !mesh.vertex_normals.empty(), false, mesh.triangles.size(), true));
  write_vertices(out, binary, mesh.vertices, mesh.vertex_normals, {});
  std::string s;
  for (const auto& t : mesh.triangles) {
    if (binary) {
      char rec[13];
      rec[0] = 3;
      for (int k = 0; k < 3; ++k) {
        const std::int32_t v = static_cast<std::int32_t>(t[k]);
        std::memcpy(rec + 1 + 4 * k, &v, 4);
      }
      s.append(rec, 13);
    } else {
      s += "3";
      for (int k = 0; k < 3; ++k) { s += ' '; append_uint(s, t[k]); }
      s += '\n';
    }
    if (s.size() > (1 << 20)) { out.write(s); s.clear(); }
  }
  out.write(s);
  out.close();
}

}  // namespace cellmap::io
