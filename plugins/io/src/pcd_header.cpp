#include "pcd_header.hpp"

#include <fmt/format.h>

#include "numbers.hpp"

namespace cellmap::io {
namespace {

std::vector<std::string_view> rest_tokens(Tokens& t) {
  std::vector<std::string_view> v;
  std::string_view tok;
  while (t.next(tok)) v.push_back(tok);
  return v;
}

std::uint64_t header_uint(const std::string& file, int line, const char* key, std::string_view tok) {
  std::uint64_t v = 0;
  if (!parse_uint(tok, v)) fail_line(file, line, fmt::format("{} '{}' is not a non-negative integer", key, tok));
  return v;
}

}  // namespace

PcdHeader parse_pcd_header(const FileBuffer& f) {
  const std::string& file = f.name();
  if (f.size() == 0) fail(file, "empty file, not a PCD");
  PcdHeader h;
  std::vector<std::string_view> names, sizes, types, counts;
  int names_line = 0, sizes_line = 0, types_line = 0, counts_line = 0, width_line = 0;
  bool has_points = false, has_width = false;
  int points_line = 0;

  LineCursor lines(f.data(), f.data() + f.size());
  std::string_view line;
  bool done = false;
  while (!done && lines.next(line)) {
    const int n = lines.line_no();
    std::string_view s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    Tokens t(s);
    std::string_view key;
    t.next(key);
    auto vals = rest_tokens(t);
    auto need_one = [&](const char* k) {
      if (vals.size() != 1) fail_line(file, n, fmt::format("{} needs one value, got {}", k, vals.size()));
    };
    if (key == "VERSION") {
    } else if (key == "FIELDS" || key == "COLUMNS") {
      names = vals;
      names_line = n;
    } else if (key == "SIZE") {
      sizes = vals;
      sizes_line = n;
    } else if (key == "TYPE") {
      types = vals;
      types_line = n;
    } else if (key == "COUNT") {
      counts = vals;
      counts_line = n;
    } else if (key == "WIDTH") {
      need_one("WIDTH");
      h.width = header_uint(file, n, "WIDTH", vals[0]);
      has_width = true;
      width_line = n;
    } else if (key == "HEIGHT") {
      need_one("HEIGHT");
      h.height = header_uint(file, n, "HEIGHT", vals[0]);
    } else if (key == "VIEWPOINT") {
      if (vals.size() != 7) fail_line(file, n, fmt::format("VIEWPOINT needs 7 values, got {}", vals.size()));
    } else if (key == "POINTS") {
      need_one("POINTS");
      h.points = header_uint(file, n, "POINTS", vals[0]);
      has_points = true;
      points_line = n;
    } else if (key == "DATA") {
      need_one("DATA");
      h.data = std::string(vals[0]);
      if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed")
        fail_line(file, n, fmt::format("DATA '{}' is none of ascii, binary, binary_compressed", h.data));
      h.data_line = n;
      h.data_offset = static_cast<std::size_t>(lines.position() - f.data());
      done = true;
    } else {
      const std::string shown(key.substr(0, 40));
      if (n == 1) fail_line(file, n, fmt::format("not a PCD file (starts with '{}')", shown));
      fail_line(file, n, fmt::format("unknown header entry '{}'", shown));
    }
  }
  if (!done) fail(file, fmt::format("truncated header: no DATA line in {} lines", lines.line_no()));
  if (names.empty()) fail(file, "header has no FIELDS line");
  const std::size_t nf = names.size();
  if (sizes.size() != nf)
    fail_line(file, sizes_line ? sizes_line : h.data_line,
              fmt::format("SIZE has {} entries for {} FIELDS", sizes.size(), nf));
  if (!types.empty() && types.size() != nf)
    fail_line(file, types_line, fmt::format("TYPE has {} entries for {} FIELDS", types.size(), nf));
  if (!counts.empty() && counts.size() != nf)
    fail_line(file, counts_line, fmt::format("COUNT has {} entries for {} FIELDS", counts.size(), nf));
  if (!has_width) fail(file, "header has no WIDTH line");

  std::size_t offset = 0, token = 0;
  for (std::size_t i = 0; i < nf; ++i) {
    PcdField fd;
    fd.name = std::string(names[i]);
    const std::uint64_t size = header_uint(file, sizes_line, "SIZE", sizes[i]);
    if (size != 1 && size != 2 && size != 4 && size != 8)
      fail_line(file, sizes_line, fmt::format("field '{}' has SIZE {}, not 1, 2, 4 or 8", fd.name, size));
    fd.size = static_cast<int>(size);
    if (!types.empty()) {
      if (types[i].size() != 1 || (types[i][0] != 'F' && types[i][0] != 'I' && types[i][0] != 'U'))
        fail_line(file, types_line, fmt::format("field '{}' has TYPE '{}', not F, I or U", fd.name, types[i]));
      fd.type = types[i][0];
    }
    if (fd.type == 'F' && fd.size != 4 && fd.size != 8)
      fail_line(file, types_line, fmt::format("field '{}' is TYPE F with SIZE {}", fd.name, fd.size));
    if (!counts.empty()) {
      const std::uint64_t c = header_uint(file, counts_line, "COUNT", counts[i]);
      if (c == 0 || c > (1u << 20)) fail_line(file, counts_line, fmt::format("field '{}' has COUNT {}", fd.name, c));
      fd.count = static_cast<int>(c);
    }
    fd.offset = offset;
    fd.token = token;
    offset += static_cast<std::size_t>(fd.size) * fd.count;
    token += fd.count;
    h.fields.push_back(std::move(fd));
  }
  h.point_size = offset;
  h.columns = token;
  if (!has_points) h.points = h.width * h.height;
  else if (h.width * h.height != h.points)
    fail_line(file, points_line, fmt::format("POINTS {} is not WIDTH {} x HEIGHT {}", h.points, h.width, h.height));
  (void)width_line;
  (void)names_line;
  for (const char* axis : {"x", "y", "z"}) {
    const int i = h.find(axis);
    if (i < 0) fail_line(file, names_line, fmt::format("FIELDS has no '{}'", axis));
    if (h.fields[i].count != 1)
      fail_line(file, counts_line, fmt::format("field '{}' has COUNT {}, expected 1", axis, h.fields[i].count));
  }
  return h;
}

}  // namespace cellmap::io
