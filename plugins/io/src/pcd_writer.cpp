#include <fmt/format.h>

#include <cstring>
#include <vector>

#include "file_buffer.hpp"
#include "formats.hpp"
#include "lzf.hpp"
#include "numbers.hpp"

namespace cellmap::io {
namespace {

// Colour goes out as PCL's packed rgb with alpha 0, as in PCL's own office1.pcd.
inline std::uint32_t packed(std::uint32_t c) { return c & 0xffffffu; }

std::string header(const PointCloud& c, const std::string& data) {
  std::string fields = "x y z", sizes = "4 4 4", types = "F F F", counts = "1 1 1";
  if (c.has_normals()) {
    fields += " normal_x normal_y normal_z";
    sizes += " 4 4 4";
    types += " F F F";
    counts += " 1 1 1";
  }
  if (c.has_colors()) {
    fields += " rgb";
    sizes += " 4";
    // PCL reads an ascii rgb of TYPE F as a float value, so in ascii it must be TYPE U (as PCL writes it).
    types += data == "ascii" ? " U" : " F";
    counts += " 1";
  }
  return fmt::format(
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS {}\nSIZE {}\nTYPE {}\nCOUNT {}\n"
      "WIDTH {}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {}\nDATA {}\n",
      fields, sizes, types, counts, c.size(), c.size(), data);
}

void write_ascii(const PointCloud& c, OutFile& out) {
  std::string s;
  s.reserve(1 << 20);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& p = c.points[i];
    append_float(s, p.x()); s += ' ';
    append_float(s, p.y()); s += ' ';
    append_float(s, p.z());
    if (c.has_normals()) {
      const auto& n = c.normals[i];
      s += ' '; append_float(s, n.x());
      s += ' '; append_float(s, n.y());
      s += ' '; append_float(s, n.z());
    }
    if (c.has_colors()) { s += ' '; append_uint(s, packed(c.colors[i])); }
    s += '\n';
    if (s.size() > (1 << 20) - 256) { out.write(s); s.clear(); }
  }
  out.write(s);
}

std::size_t floats_per_point(const PointCloud& c) {
  return 3 + (c.has_normals() ? 3 : 0) + (c.has_colors() ? 1 : 0);
}

void write_binary(const PointCloud& c, OutFile& out) {
  const std::size_t k = floats_per_point(c), n = c.size();
  std::vector<std::uint32_t> buf(k * n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t* q = &buf[i * k];
    std::memcpy(q, c.points[i].data(), 12);
    if (c.has_normals()) std::memcpy(q + 3, c.normals[i].data(), 12);
    if (c.has_colors()) q[k - 1] = packed(c.colors[i]);
  }
  out.write(buf.data(), buf.size() * 4);
}

void write_compressed(const PointCloud& c, OutFile& out) {
  const std::size_t k = floats_per_point(c), n = c.size();
  // Field by field (all x, then all y, ...): neighbouring values of one field compress far better.
  std::vector<std::uint32_t> soa(k * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) std::memcpy(&soa[a * n + i], &c.points[i][a], 4);
    if (c.has_normals())
      for (int a = 0; a < 3; ++a) std::memcpy(&soa[(3 + a) * n + i], &c.normals[i][a], 4);
    if (c.has_colors()) soa[(k - 1) * n + i] = packed(c.colors[i]);
  }
  std::vector<std::uint8_t> z;
  const std::size_t bytes = soa.size() * 4;
  lzf_compress(reinterpret_cast<const std::uint8_t*>(soa.data()), bytes, z);
  if (bytes > 0xffffffffu || z.size() > 0xffffffffu)
    fail(out.name(), "binary_compressed cannot hold more than 4 GiB of point data");
  const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(z.size()), static_cast<std::uint32_t>(bytes)};
  out.write(sizes, 8);
  out.write(z.data(), z.size());
}

}  // namespace

void write_pcd(const PointCloud& cloud, const std::filesystem::path& path, const std::string& encoding) {
  cloud.check_consistent(path.string());
  if (encoding != "ascii" && encoding != "binary" && encoding != "binary_compressed")
    fail(path.string(), fmt::format("PCD encoding '{}' is none of ascii, binary, binary_compressed", encoding));
  OutFile out(path);
  out.write(header(cloud, encoding));
  if (encoding == "ascii") write_ascii(cloud, out);
  else if (encoding == "binary") write_binary(cloud, out);
  else write_compressed(cloud, out);
  out.close();
}

}  // namespace cellmap::io
