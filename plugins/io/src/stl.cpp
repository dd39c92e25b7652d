#include <fmt/format.h>

#include <Eigen/Geometry>
#include <array>
#include <cctype>
#include <cstring>
#include <unordered_map>

#include "file_buffer.hpp"
#include "formats.hpp"
#include "numbers.hpp"

namespace cellmap::io {
namespace {

// STL repeats every corner; identical coordinates (bit for bit, -0 taken as 0) become one vertex.
class Welder {
 public:
  explicit Welder(TriangleMesh& m) : m_(m) {}
  std::uint32_t add(const Eigen::Vector3f& p) {
    Key k;
    for (int a = 0; a < 3; ++a) {
      const float v = p[a] == 0.0f ? 0.0f : p[a];
      std::memcpy(&k.b[a], &v, 4);
    }
    auto it = index_.emplace(k, static_cast<std::uint32_t>(m_.vertices.size()));
    if (it.second) m_.vertices.push_back(p);
    return it.first->second;
  }
  void reserve(std::size_t n) { index_.reserve(n); m_.vertices.reserve(n); }

 private:
  struct Key {
    std::uint32_t b[3];
    bool operator==(const Key& o) const { return b[0] == o.b[0] && b[1] == o.b[1] && b[2] == o.b[2]; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.b[0] * 0x9E3779B97F4A7C15ull;
      h ^= (k.b[1] + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2));
      h ^= (k.b[2] * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2));
      return static_cast<std::size_t>(h ^ (h >> 29));
    }
  };
  TriangleMesh& m_;
  std::unordered_map<Key, std::uint32_t, Hash> index_;
};

void check_finite(const std::string& file, const Eigen::Vector3f& p, std::size_t tri, int line) {
  if (p.allFinite()) return;
  const std::string what = fmt::format("triangle {} has a non-finite vertex", tri);
  if (line > 0) fail_line(file, line, what);
  fail(file, what);
}

MeshReadResult read_binary(const FileBuffer& f) {
  const std::uint32_t n = load_le<std::uint32_t>(f.data() + 80);
  auto m = std::make_shared<TriangleMesh>();
  Welder w(*m);
  w.reserve(n / 2 + 16);
  m->triangles.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const char* rec = f.data() + 84 + std::size_t(i) * 50;
    std::array<std::uint32_t, 3> t;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f p(load_le<float>(rec + 12 + 12 * k), load_le<float>(rec + 16 + 12 * k),
                              load_le<float>(rec + 20 + 12 * k));
      check_finite(f.name(), p, i, 0);
      t[k] = w.add(p);
    }
    m->triangles.push_back(t);
  }
  require_faces(*m, f.name());
  return {m, "stl", "binary"};
}

MeshReadResult read_ascii(const FileBuffer& f) {
  const std::string& file = f.name();
  auto m = std::make_shared<TriangleMesh>();
  Welder w(*m);
  LineCursor lines(f.data(), f.data() + f.size());
  std::string_view line;
  std::uint32_t corner[3];
  int corners = -1;  // -1: outside a facet
  bool in_solid = false, ended = false;
  long group = -1;
  std::vector<std::uint32_t> groups;
  while (lines.next(line)) {
    const int n = lines.line_no();
    Tokens t(line);
    std::string_view key;
    if (!t.next(key)) continue;
    if (key == "solid") {
      if (in_solid) fail_line(file, n, "'solid' inside a solid");
      in_solid = true;
      ended = false;
      std::string name(trim(t.rest()));
      m->group_names.push_back(name.empty() ? "solid" : name);
      group = static_cast<long>(m->group_names.size()) - 1;
    } else if (!in_solid) {
      fail_line(file, n, fmt::format("'{}' outside a solid", key.substr(0, 40)));
    } else if (key == "facet") {
      if (corners >= 0) fail_line(file, n, "'facet' inside a facet");
      corners = 0;
    } else if (key == "outer" || key == "endloop") {
    } else if (key == "vertex") {
      if (corners < 0) fail_line(file, n, "'vertex' outside a facet");
      if (corners >= 3) fail_line(file, n, "facet has more than 3 vertices");
      Eigen::Vector3f p;
      std::string_view tok;
      for (int a = 0; a < 3; ++a) {
        if (!t.next(tok)) fail_line(file, n, fmt::format("vertex needs 3 coordinates, got {}", a));
        if (!parse_float(tok, p[a])) fail_line(file, n, fmt::format("cannot read '{}' as a coordinate", tok.substr(0, 40)));
      }
      check_finite(file, p, m->triangles.size(), n);
      corner[corners++] = w.add(p);
    } else if (key == "endfacet") {
      if (corners != 3) fail_line(file, n, fmt::format("facet has {} vertices, expected 3", corners < 0 ? 0 : corners));
      m->triangles.push_back({corner[0], corner[1], corner[2]});
      groups.push_back(static_cast<std::uint32_t>(group));
      corners = -1;
    } else if (key == "endsolid") {
      if (corners >= 0) fail_line(file, n, "'endsolid' inside a facet");
      in_solid = false;
      ended = true;
    } else {
      fail_line(file, n, fmt::format("unknown STL keyword '{}'", key.substr(0, 40)));
    }
  }
  if (in_solid || !ended) fail(file, fmt::format("truncated: no 'endsolid' after line {}", lines.line_no()));
  // One solid is the usual case: a single group says nothing, so only several solids become groups.
  if (m->group_names.size() > 1) m->triangle_group = std::move(groups);
  else m->group_names.clear();
  require_faces(*m, file);
  return {m, "stl", "ascii"};
}

}  // namespace

MeshReadResult read_stl(const std::filesystem::path& path) {
  FileBuffer f(path);
  if (f.size() == 0) fail(f.name(), "empty file, not an STL");
  // Binary STL headers often begin with "solid" too: the size formula decides, the keyword only breaks ties.
  if (f.size() >= 84) {
    const std::uint64_t n = load_le<std::uint32_t>(f.data() + 80);
    if (84 + 50 * n == f.size()) return read_binary(f);
  }
  std::size_t i = 0;
  while (i < f.size() && std::isspace(static_cast<unsigned char>(f.data()[i]))) ++i;
  const bool solid = f.size() - i >= 5 && std::memcmp(f.data() + i, "solid", 5) == 0;
  bool text = solid;
  for (std::size_t k = 0; text && k < std::min<std::size_t>(f.size(), 1024); ++k) {
    const unsigned char c = f.data()[k];
    if (c < 9 || (c > 13 && c < 32) || c == 127) text = false;
  }
  if (text) return read_ascii(f);
  if (f.size() >= 84 && f.size() >= 84 + 50 * std::uint64_t(load_le<std::uint32_t>(f.data() + 80)))
    return read_binary(f);  // some exporters pad binary files after the last triangle
  if (f.size() < 84) fail(f.name(), fmt::format("truncated: {} bytes, a binary STL header alone is 84", f.size()));
  const std::uint64_t n = load_le<std::uint32_t>(f.data() + 80);
  fail(f.name(), fmt::format("truncated: header says {} triangles, data holds {}", n, (f.size() - 84) / 50));
}

void write_stl(const TriangleMesh& mesh, const std::filesystem::path& path, const std::string& encoding) {
  mesh.check_consistent(path.string());
  const bool binary = encoding == "binary";
  if (!binary && encoding != "ascii")
    fail(path.string(), fmt::format("STL encoding '{}' is neither binary nor ascii", encoding));
  OutFile out(path);
  auto facet_normal = [&](const std::array<std::uint32_t, 3>& t) {
    const Eigen::Vector3f a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Eigen::Vector3f nrm = (b - a).cross(c - a);
    const float len = nrm.norm();
    return len > 0 ? Eigen::Vector3f(nrm / len) : Eigen::Vector3f::Zero();
  };
  std::string s;
  if (binary) {
    char head[84] = {};
    std::snprintf(head, 80, "binary STL written by cellmap io");
    const std::uint32_t n = static_cast<std::uint32_t>(mesh.triangles.size());
    std::memcpy(head + 80, &n, 4);
    out.write(head, 84);
    for (const auto& t : mesh.triangles) {
      char rec[50] = {};
      const Eigen::Vector3f nrm = facet_normal(t);
      std::memcpy(rec, nrm.data(), 12);
      for (int k = 0; k < 3; ++k) std::memcpy(rec + 12 + 12 * k, mesh.vertices[t[k]].data(), 12);
      s.append(rec, 50);
      if (s.size() > (1 << 20)) { out.write(s); s.clear(); }
    }
  } else {
    s = "solid cellmap\n";
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3f nrm = facet_normal(t);
      s += "  facet normal ";
      for (int a = 0; a < 3; ++a) { append_float(s, nrm[a]); s += a < 2 ? " " : "\n"; }
      s += "    outer loop\n";
      for (int k = 0; k < 3; ++k) {
        s += "      vertex ";
        for (int a = 0; a < 3; ++a) { append_float(s, mesh.vertices[t[k]][a]); s += a < 2 ? " " : "\n"; }
      }
      s += "    endloop\n  endfacet\n";
      if (s.size() > (1 << 20)) { out.write(s); s.clear(); }
    }
    s += "endsolid cellmap\n";
  }
  out.write(s);
  out.close();
}

}  // namespace cellmap::io
