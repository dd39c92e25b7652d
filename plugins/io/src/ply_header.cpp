#include "ply_header.hpp"

#include <fmt/format.h>

#include "numbers.hpp"

namespace cellmap::io {
namespace {

bool scalar_from_name(std::string_view n, Scalar& s) {
  struct Named { const char* name; Scalar s; };
  static const Named names[] = {
      {"char", Scalar::I1},   {"int8", Scalar::I1},    {"uchar", Scalar::U1},  {"uint8", Scalar::U1},
      {"short", Scalar::I2},  {"int16", Scalar::I2},   {"ushort", Scalar::U2}, {"uint16", Scalar::U2},
      {"int", Scalar::I4},    {"int32", Scalar::I4},   {"uint", Scalar::U4},   {"uint32", Scalar::U4},
      {"float", Scalar::F4},  {"float32", Scalar::F4}, {"double", Scalar::F8}, {"float64", Scalar::F8}};
  for (const auto& x : names)
    if (n == x.name) { s = x.s; return true; }
  return false;
}

}  // namespace

PlyHeader parse_ply_header(const FileBuffer& f) {
  const std::string& file = f.name();
  PlyHeader h;
  LineCursor lines(f.data(), f.data() + f.size());
  std::string_view line;
  if (!lines.next(line) || trim(line) != "ply") fail_line(file, 1, "not a PLY file (no 'ply' magic)");
  bool have_format = false, done = false;
  while (!done && lines.next(line)) {
    const int n = lines.line_no();
    Tokens t(line);
    std::string_view key;
    if (!t.next(key)) continue;
    if (key == "comment" || key == "obj_info") continue;
    std::vector<std::string_view> v;
    for (std::string_view s; t.next(s);) v.push_back(s);
    if (key == "format") {
      if (v.size() != 2) fail_line(file, n, "format line needs an encoding and a version");
      h.encoding_name = std::string(v[0]);
      if (v[0] == "ascii") h.encoding = PlyHeader::Encoding::Ascii;
      else if (v[0] == "binary_little_endian") h.encoding = PlyHeader::Encoding::Little;
      else if (v[0] == "binary_big_endian") h.encoding = PlyHeader::Encoding::Big;
      else fail_line(file, n, fmt::format("unknown PLY encoding '{}'", v[0]));
      have_format = true;
    } else if (key == "element") {
      if (v.size() != 2) fail_line(file, n, "element line needs a name and a count");
      PlyElement e;
      e.name = std::string(v[0]);
      if (!parse_uint(v[1], e.count)) fail_line(file, n, fmt::format("element count '{}' is not a number", v[1]));
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) fail_line(file, n, "property before any element");
      PlyProperty p;
      if (!v.empty() && v[0] == "list") {
        if (v.size() != 4) fail_line(file, n, "list property needs a count type, an item type and a name");
        p.list = true;
        if (!scalar_from_name(v[1], p.count_type) || p.count_type == Scalar::F4 || p.count_type == Scalar::F8)
          fail_line(file, n, fmt::format("bad list count type '{}'", v[1]));
        if (!scalar_from_name(v[2], p.type)) fail_line(file, n, fmt::format("unknown property type '{}'", v[2]));
        p.name = std::string(v[3]);
      } else {
        if (v.size() != 2) fail_line(file, n, "property needs a type and a name");
        if (!scalar_from_name(v[0], p.type)) fail_line(file, n, fmt::format("unknown property type '{}'", v[0]));
        p.name = std::string(v[1]);
      }
      h.elements.back().props.push_back(std::move(p));
    } else if (key == "end_header") {
      done = true;
      h.data_offset = static_cast<std::size_t>(lines.position() - f.data());
      h.first_data_line = n + 1;
    } else {
      fail_line(file, n, fmt::format("unknown header entry '{}'", key.substr(0, 40)));
    }
  }
  if (!done) fail(file, "truncated header: no end_header line");
  if (!have_format) fail(file, "header has no format line");
  return h;
}

PlyBody::PlyBody(const FileBuffer& f, const PlyHeader& h)
    : f_(f), h_(h), p_(f.data() + h.data_offset), end_(f.data() + f.size()),
      lines_(f.data() + h.data_offset, f.data() + f.size(), h.first_data_line) {}

void PlyBody::truncated(const PlyElement& e, std::uint64_t index) {
  fail(f_.name(), fmt::format("truncated: header says {} {} elements, data holds {}", e.count, e.name, index));
}

template <bool Big>
void PlyBody::read_binary(const PlyElement& e, std::uint64_t index, PlyInstance& out, bool keep_lists) {
  out.scalars.resize(e.props.size());
  out.lists.resize(e.props.size());
  for (std::size_t k = 0; k < e.props.size(); ++k) {
    const PlyProperty& p = e.props[k];
    if (!p.list) {
      const int sz = scalar_size(p.type);
      if (end_ - p_ < sz) truncated(e, index);
      out.scalars[k] = load_scalar<Big>(p_, p.type);
      p_ += sz;
      continue;
    }
    const int csz = scalar_size(p.count_type);
    if (end_ - p_ < csz) truncated(e, index);
    const double c = load_scalar<Big>(p_, p.count_type);
    p_ += csz;
    if (c < 0) fail(f_.name(), fmt::format("{} {}: negative list length {}", e.name, index, c));
    const std::size_t count = static_cast<std::size_t>(c), isz = scalar_size(p.type);
    if (static_cast<std::size_t>(end_ - p_) < count * isz) truncated(e, index);
    auto& l = out.lists[k];
    l.clear();
    if (keep_lists)
      for (std::size_t j = 0; j < count; ++j) l.push_back(load_scalar<Big>(p_ + j * isz, p.type));
    p_ += count * isz;
  }
}

void PlyBody::read(const PlyElement& e, std::uint64_t index, PlyInstance& out, bool keep_lists) {
  if (h_.encoding == PlyHeader::Encoding::Little) return read_binary<false>(e, index, out, keep_lists);
  if (h_.encoding == PlyHeader::Encoding::Big) return read_binary<true>(e, index, out, keep_lists);
  out.scalars.resize(e.props.size());
  out.lists.resize(e.props.size());
  std::string_view line;
  do {
    if (!lines_.next(line)) truncated(e, index);
  } while (trim(line).empty());
  const int n = lines_.line_no();
  Tokens t(line);
  std::string_view tok;
  auto number = [&](const PlyProperty& p) {
    if (!t.next(tok)) fail_line(f_.name(), n, fmt::format("{} {}: line ends before '{}'", e.name, index, p.name));
    double v;
    if (!parse_double(tok, v)) fail_line(f_.name(), n, fmt::format("cannot read '{}' as {}", tok, p.name));
    return v;
  };
  for (std::size_t k = 0; k < e.props.size(); ++k) {
    const PlyProperty& p = e.props[k];
    if (!p.list) { out.scalars[k] = number(p); continue; }
    const double c = number(p);
    // Checked before the cast: nan or 1e30 cast to an integer is undefined (found by fuzz_ply). No list in a
    // line of text can hold more items than the file has bytes.
    if (!(c >= 0 && c <= static_cast<double>(f_.size())) || c != static_cast<double>(static_cast<std::int64_t>(c)))
      fail_line(f_.name(), n, fmt::format("bad list length '{}' for {}", c, p.name));
    auto& l = out.lists[k];
    l.clear();
    for (std::int64_t j = 0; j < static_cast<std::int64_t>(c); ++j) {
      const double v = number(p);
      if (keep_lists) l.push_back(v);
    }
  }
  if (t.next(tok)) fail_line(f_.name(), n, fmt::format("{} {}: more values than its {} properties", e.name, index, e.props.size()));
}

void PlyBody::skip(const PlyElement& e) {
  bool fixed = h_.encoding != PlyHeader::Encoding::Ascii;
  std::size_t bytes = 0;
  for (const auto& p : e.props) {
    if (p.list) fixed = false;
    bytes += scalar_size(p.type);
  }
  if (fixed) {
    if (e.count > static_cast<std::uint64_t>(end_ - p_) / (bytes ? bytes : 1)) truncated(e, (end_ - p_) / (bytes ? bytes : 1));
    p_ += e.count * bytes;
    return;
  }
  PlyInstance scratch;
  for (std::uint64_t i = 0; i < e.count; ++i) read(e, i, scratch, false);
}

}  // namespace cellmap::io
