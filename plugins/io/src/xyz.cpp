#include <fmt/format.h>

#include "cloud_builder.hpp"
#include "numbers.hpp"

namespace cellmap::io {

CloudReadResult read_xyz(const std::filesystem::path& path, const CloudReadOptions& options) {
  FileBuffer f(path);
  const std::string& file = f.name();
  CloudBuilder b(file, options, false, false, f.size() / 24);
  LineCursor lines(f.data(), f.data() + f.size());
  std::string_view line;
  std::size_t i = 0;
  const char* axes[3] = {"x", "y", "z"};
  while (lines.next(line)) {
    const int n = lines.line_no();
    std::string_view s = trim(line);
    if (s.empty() || s[0] == '#' || s.substr(0, 2) == "//") continue;
    // Columns are separated by blanks, commas or semicolons; columns after the third are ignored.
    float v[3];
    int k = 0;
    std::size_t pos = 0;
    while (k < 3) {
      while (pos < s.size() && (s[pos] == ' ' || s[pos] == '\t' || s[pos] == ',' || s[pos] == ';')) ++pos;
      if (pos >= s.size()) break;
      std::size_t e = pos;
      while (e < s.size() && s[e] != ' ' && s[e] != '\t' && s[e] != ',' && s[e] != ';') ++e;
      const std::string_view tok = s.substr(pos, e - pos);
      if (!parse_float(tok, v[k])) fail_line(file, n, fmt::format("cannot read '{}' as {}", tok.substr(0, 40), axes[k]));
      ++k;
      pos = e;
    }
    if (k < 3) fail_line(file, n, fmt::format("expected x y z, got {} values", k));
    b.keep(v[0], v[1], v[2], i++, n);
  }
  return b.finish("xyz", "ascii");
}

void write_xyz(const PointCloud& cloud, const std::filesystem::path& path) {
  OutFile out(path);
  std::string s;
  s.reserve(1 << 20);
  for (const auto& p : cloud.points) {
    append_float(s, p.x()); s += ' ';
    append_float(s, p.y()); s += ' ';
    append_float(s, p.z()); s += '\n';
    if (s.size() > (1 << 20) - 64) { out.write(s); s.clear(); }
  }
  out.write(s);
  out.close();
}

}  // namespace cellmap::io
