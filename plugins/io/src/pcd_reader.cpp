#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "cloud_builder.hpp"
#include "lzf.hpp"
#include "numbers.hpp"
#include "pcd_header.hpp"
#include "value_codec.hpp"

namespace cellmap::io {
namespace {

// Where one value of every point lives: base + index * stride.
struct Column {
  const char* base = nullptr;
  std::size_t stride = 0;
  Scalar type = Scalar::F4;
  float get(std::size_t i) const { return load_float(base + i * stride, type); }
};

struct Roles {
  int xyz[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};
  int color = -1;
  bool has_normals() const { return normal[0] >= 0 && normal[1] >= 0 && normal[2] >= 0; }
};

Roles find_roles(const PcdHeader& h) {
  Roles r;
  r.xyz[0] = h.find("x");
  r.xyz[1] = h.find("y");
  r.xyz[2] = h.find("z");
  r.normal[0] = h.find("normal_x");
  r.normal[1] = h.find("normal_y");
  r.normal[2] = h.find("normal_z");
  for (int& n : r.normal)
    if (n >= 0 && h.fields[n].count != 1) n = -1;
  if (!r.has_normals()) r.normal[0] = r.normal[1] = r.normal[2] = -1;
  for (const char* name : {"rgb", "rgba"}) {
    const int c = h.find(name);
    if (c >= 0 && h.fields[c].size == 4 && h.fields[c].count == 1) { r.color = c; break; }
  }
  return r;
}

// Binary and decompressed binary_compressed differ only in where each column starts and its stride.
CloudReadResult assemble(const std::string& file, const PcdHeader& h, const Roles& r,
                         const std::vector<Column>& col, const CloudReadOptions& opt) {
  const bool normals = r.has_normals(), colors = r.color >= 0;
  CloudBuilder b(file, opt, normals, colors, h.points);
  const Column &cx = col[r.xyz[0]], &cy = col[r.xyz[1]], &cz = col[r.xyz[2]];
  const bool fast = cx.type == Scalar::F4 && cy.type == Scalar::F4 && cz.type == Scalar::F4;
  for (std::size_t i = 0; i < h.points; ++i) {
    float x, y, z;
    if (fast) {
      x = load_le<float>(cx.base + i * cx.stride);
      y = load_le<float>(cy.base + i * cy.stride);
      z = load_le<float>(cz.base + i * cz.stride);
    } else {
      x = cx.get(i), y = cy.get(i), z = cz.get(i);
    }
    if (!b.keep(x, y, z, i, 0)) continue;
    if (normals) b.normal(col[r.normal[0]].get(i), col[r.normal[1]].get(i), col[r.normal[2]].get(i));
    if (colors) b.color(load_le<std::uint32_t>(col[r.color].base + i * col[r.color].stride));
  }
  return b.finish("pcd", h.data);
}

CloudReadResult read_binary(const FileBuffer& f, const PcdHeader& h, const Roles& r, const CloudReadOptions& opt) {
  const std::size_t avail = f.size() - h.data_offset;
  if (h.points > avail / h.point_size)
    fail(f.name(), fmt::format("truncated: header says {} points, data holds {}", h.points, avail / h.point_size));
  std::vector<Column> col(h.fields.size());
  for (std::size_t k = 0; k < h.fields.size(); ++k)
    col[k] = {f.data() + h.data_offset + h.fields[k].offset, h.point_size,
              pcd_scalar(h.fields[k].type, h.fields[k].size)};
  return assemble(f.name(), h, r, col, opt);
}

CloudReadResult read_compressed(const FileBuffer& f, const PcdHeader& h, const Roles& r,
                                const CloudReadOptions& opt) {
  const std::size_t avail = f.size() - h.data_offset;
  if (h.points > (std::size_t(1) << 40) / h.point_size)
    fail(f.name(), fmt::format("header says {} points: more than any file can hold", h.points));
  const std::size_t need = h.points * h.point_size;
  if (avail < 8) {
    if (h.points == 0) return CloudBuilder(f.name(), opt, false, false, 0).finish("pcd", h.data);
    fail(f.name(), fmt::format("truncated: header says {} points, data holds 0 (no compressed block sizes)",
                               h.points));
  }
  const char* p = f.data() + h.data_offset;
  const std::uint32_t csize = load_le<std::uint32_t>(p), usize = load_le<std::uint32_t>(p + 4);
  if (usize != need)
    fail(f.name(), fmt::format("compressed block expands to {} bytes, header's {} points of {} bytes need {}",
                               usize, h.points, h.point_size, need));
  if (avail - 8 < csize)
    fail(f.name(), fmt::format("truncated: compressed block of {} bytes, file holds {} after the header", csize,
                               avail - 8));
  // LZF's longest back-reference is 3 bytes for 264: a block that claims more than that ratio is corrupt, and
  // must not get its claimed (up to 4 GB) buffer before the decompressor finds out.
  if (need > std::size_t(csize) * 88 + 8)
    fail(f.name(), fmt::format("compressed block of {} bytes cannot expand to the {} bytes the header's {} points need",
                               csize, need, h.points));
  std::vector<std::uint8_t> buf(need);
  std::string err;
  const long got = lzf_decompress(reinterpret_cast<const std::uint8_t*>(p + 8), csize, buf.data(), need, err);
  if (got < 0) fail(f.name(), err);
  if (static_cast<std::size_t>(got) != need)
    fail(f.name(), fmt::format("truncated: compressed block expands to {} bytes, header says {} ({} points)", got,
                               need, h.points));
  // Decompressed data is laid out field by field: all x, then all y, ...
  std::vector<Column> col(h.fields.size());
  std::size_t start = 0;
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    const std::size_t bytes = static_cast<std::size_t>(h.fields[k].size) * h.fields[k].count;
    col[k] = {reinterpret_cast<const char*>(buf.data()) + start, bytes, pcd_scalar(h.fields[k].type, h.fields[k].size)};
    start += bytes * h.points;
  }
  return assemble(f.name(), h, r, col, opt);
}

// PCL writes a float-packed rgb as its uint32 bit pattern in ascii; a real-valued token is the float itself.
bool parse_color(std::string_view tok, std::uint32_t& out) {
  std::uint64_t u = 0;
  if (parse_uint(tok, u) && u <= 0xffffffffull) { out = static_cast<std::uint32_t>(u); return true; }
  std::int64_t s = 0;
  if (parse_int(tok, s) && s >= INT32_MIN) { out = static_cast<std::uint32_t>(static_cast<std::int32_t>(s)); return true; }
  float fv = 0;
  if (!parse_float(tok, fv)) return false;
  std::memcpy(&out, &fv, 4);
  return true;
}

CloudReadResult read_ascii(const FileBuffer& f, const PcdHeader& h, const Roles& r, const CloudReadOptions& opt) {
  const std::string& file = f.name();
  const bool normals = r.has_normals(), colors = r.color >= 0;
  // A garbled POINTS must not reserve gigabytes: every ascii value takes at least two bytes.
  const std::size_t most = (f.size() - h.data_offset) / (2 * h.columns) + 1;
  CloudBuilder b(file, opt, normals, colors, std::min<std::size_t>(h.points, most));
  LineCursor lines(f.data() + h.data_offset, f.data() + f.size(), h.data_line + 1);
  std::vector<std::string_view> tok(h.columns);
  const char* names[3] = {"x", "y", "z"};
  auto value = [&](int field, int line) {
    float v;
    const std::string_view t = tok[h.fields[field].token];
    if (!parse_float(t, v))
      fail_line(file, line, fmt::format("cannot read '{}' as {}", t, h.fields[field].name));
    return v;
  };
  std::size_t i = 0;
  std::string_view line;
  while (lines.next(line)) {
    const int n = lines.line_no();
    Tokens t(line);
    std::size_t k = 0;
    std::string_view s;
    while (t.next(s)) {
      if (k < h.columns) tok[k] = s;
      ++k;
    }
    if (k == 0) continue;  // blank line
    if (i >= h.points) fail_line(file, n, fmt::format("more data than the {} points the header says", h.points));
    if (k != h.columns) fail_line(file, n, fmt::format("expected {} values, got {}", h.columns, k));
    float xyz[3];
    for (int a = 0; a < 3; ++a) {
      const std::string_view tv = tok[h.fields[r.xyz[a]].token];
      if (!parse_float(tv, xyz[a])) fail_line(file, n, fmt::format("cannot read '{}' as {}", tv, names[a]));
    }
    if (b.keep(xyz[0], xyz[1], xyz[2], i, n)) {
      if (normals) b.normal(value(r.normal[0], n), value(r.normal[1], n), value(r.normal[2], n));
      if (colors) {
        std::uint32_t c;
        const std::string_view tv = tok[h.fields[r.color].token];
        if (!parse_color(tv, c)) fail_line(file, n, fmt::format("cannot read '{}' as {}", tv, h.fields[r.color].name));
        b.color(c);
      }
    }
    ++i;
  }
  if (i < h.points) fail(file, fmt::format("truncated: header says {} points, data holds {}", h.points, i));
  return b.finish("pcd", "ascii");
}

}  // namespace

CloudReadResult read_pcd(const std::filesystem::path& path, const CloudReadOptions& options) {
  FileBuffer f(path);
  const PcdHeader h = parse_pcd_header(f);
  const Roles r = find_roles(h);
  if (h.data == "ascii") return read_ascii(f, h, r, options);
  if (h.data == "binary") return read_binary(f, h, r, options);
  return read_compressed(f, h, r, options);
}

}  // namespace cellmap::io
