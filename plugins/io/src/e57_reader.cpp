// ASTM E57 (E2807-11), the format terrestrial laser scanners export (Faro, Leica, Trimble): 1024-byte pages, each
// ending in a CRC-32C; an XML section that describes the scans; each scan's points in a CompressedVector binary
// section of data packets, one bytestream per field (bit-packed integers, scaled integers, floats). Read here
// without libE57Format, which Debian does not package.
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <algorithm>
#include <type_traits>
#include <vector>

#include "cloud_builder.hpp"
#include "file_buffer.hpp"
#include "formats.hpp"
#include "numbers.hpp"
#include "xml_tree.hpp"

namespace cellmap::io {
namespace {

}  // namespace

std::uint32_t crc32c(const unsigned char* p, std::size_t n) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

namespace {

// The file with the page checksums verified and removed: what E57 calls logical addresses index this.
class LogicalFile {
 public:
  explicit LogicalFile(const FileBuffer& f) : name_(f.name()) {
    if (f.size() < 48 || std::memcmp(f.data(), "ASTM-E57", 8) != 0) fail(name_, "not an E57 file (no ASTM-E57 signature)");
    const auto major = load_le<std::uint32_t>(f.data() + 8);
    const auto length = load_le<std::uint64_t>(f.data() + 16);
    xml_offset_ = load_le<std::uint64_t>(f.data() + 24);
    xml_length_ = load_le<std::uint64_t>(f.data() + 32);
    page_ = load_le<std::uint64_t>(f.data() + 40);
    if (major != 1) fail(name_, fmt::format("E57 version {} (only 1.x is defined)", major));
    if (length != f.size())
      fail(name_, fmt::format("truncated or padded: the header gives {} bytes, the file has {}", length, f.size()));
    if (page_ < 64 || (page_ & (page_ - 1)) != 0 || f.size() % page_ != 0)
      fail(name_, fmt::format("page size {} does not divide the file of {} bytes", page_, f.size()));
    const std::size_t pages = f.size() / page_, payload = page_ - 4;
    bytes_.resize(pages * payload);
    const auto* raw = reinterpret_cast<const unsigned char*>(f.data());
    for (std::size_t k = 0; k < pages; ++k) {
      const unsigned char* page = raw + k * page_;
      const std::uint32_t stored = load_be<std::uint32_t>(reinterpret_cast<const char*>(page + payload));
      if (crc32c(page, payload) != stored)
        fail(name_, fmt::format("page {} (bytes {}-{}) fails its checksum: the file is corrupt", k, k * page_,
                                (k + 1) * page_ - 1));
      std::memcpy(bytes_.data() + k * payload, page, payload);
    }
  }

  std::uint64_t logical(std::uint64_t physical, const std::string& what) const {
    const std::uint64_t in_page = physical % page_;
    if (in_page >= page_ - 4 || physical / page_ * page_ >= bytes_.size() / (page_ - 4) * page_)
      fail(name_, fmt::format("{}: offset {} is not inside the file's pages", what, physical));
    return physical / page_ * (page_ - 4) + in_page;
  }
  // `n` logical bytes from logical offset `at`; Error naming `what` when they run past the end.
  const unsigned char* span(std::uint64_t at, std::uint64_t n, const std::string& what) const {
    if (at > bytes_.size() || n > bytes_.size() - at)
      fail(name_, fmt::format("{}: {} bytes at {} run past the end of the file", what, n, at));
    return bytes_.data() + at;
  }
  std::string_view xml() const {
    const auto at = logical(xml_offset_, "XML section");
    return {reinterpret_cast<const char*>(span(at, xml_length_, "XML section")), xml_length_};
  }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::vector<unsigned char> bytes_;
  std::uint64_t page_ = 1024, xml_offset_ = 0, xml_length_ = 0;
};

// One field of a scan's records, as its prototype declares it.
struct Field {
  std::string name;
  enum class Kind { Float32, Float64, Integer, Scaled } kind = Kind::Float64;
  std::int64_t minimum = 0, maximum = 0;
  double scale = 1, offset = 0;
  int bits = 0;
  double low = 0, high = 0;  // the declared range in the field's units (scaled, for a ScaledInteger)
};

// An Integer, Float or ScaledInteger element with no text holds 0 (ASTM E2807 8.4: the default value);
// libE57Format writes every zero colour minimum so, as `<colorRedMinimum type="Integer"/>`.
double number(const XmlNode& n, const std::string& file, const std::string& what) {
  double v = 0;
  const auto text = trim(n.text);
  if (text.empty()) return 0;
  if (parse_double(text, v)) return v;
  fail(file, fmt::format("XML line {}: {} '{}' is not a number", n.line, what, n.text));
}

// An attribute as a number (a whole token; integer when T is), `fallback` when absent.
template <class T>
T attribute(const XmlNode& n, const char* key, T fallback, const std::string& file) {
  const std::string* s = n.attribute(key);
  if (!s) return fallback;
  bool ok = false;
  T v{};
  if constexpr (std::is_same_v<T, std::uint64_t>) ok = parse_uint(trim(*s), v);
  else if constexpr (std::is_integral_v<T>) ok = parse_int(trim(*s), v);
  else ok = parse_double(trim(*s), v);
  if (!ok)
    fail(file, fmt::format("XML line {}: {} {}='{}' is not {}", n.line, n.name, key, *s,
                           std::is_same_v<T, std::uint64_t> ? "a count" : std::is_integral_v<T> ? "an integer" : "a number"));
  return v;
}

Field field_of(const XmlNode& n, const std::string& file) {
  Field f;
  f.name = n.name;
  const std::string* type = n.attribute("type");
  const std::string t = type ? *type : "";
  if (t == "Float") {
    const std::string* p = n.attribute("precision");
    f.kind = p && *p == "single" ? Field::Kind::Float32 : Field::Kind::Float64;
    f.low = attribute(n, "minimum", 0.0, file);
    f.high = attribute(n, "maximum", 0.0, file);
    return f;
  }
  if (t != "Integer" && t != "ScaledInteger")
    fail(file, fmt::format("XML line {}: record field '{}' has type '{}' (Float, Integer or ScaledInteger)", n.line,
                           n.name, t));
  f.kind = t == "Integer" ? Field::Kind::Integer : Field::Kind::Scaled;
  f.minimum = attribute<std::int64_t>(n, "minimum", std::numeric_limits<std::int64_t>::min(), file);
  f.maximum = attribute<std::int64_t>(n, "maximum", std::numeric_limits<std::int64_t>::max(), file);
  if (f.maximum < f.minimum)
    fail(file, fmt::format("XML line {}: field '{}' has maximum {} below minimum {}", n.line, n.name, f.maximum,
                           f.minimum));
  if (f.kind == Field::Kind::Scaled) {
    f.scale = attribute(n, "scale", 1.0, file);
    f.offset = attribute(n, "offset", 0.0, file);
  }
  const auto range = static_cast<std::uint64_t>(f.maximum) - static_cast<std::uint64_t>(f.minimum);
  f.bits = range == 0 ? 0 : 64 - __builtin_clzll(range);
  f.low = static_cast<double>(f.minimum) * f.scale + f.offset;
  f.high = static_cast<double>(f.maximum) * f.scale + f.offset;
  return f;
}

// Every value of one field, from its bytestream (the buffers of all packets, in order).
std::vector<double> decode(const Field& f, std::vector<unsigned char> bytes, std::uint64_t count,
                           const std::string& file, const std::string& what) {
  const int width = f.kind == Field::Kind::Float32 ? 32 : f.kind == Field::Kind::Float64 ? 64 : f.bits;
  // Checked before anything is allocated, and without overflow: a forged recordCount is an Error, not bad_alloc.
  const std::uint64_t fit = width > 0 ? bytes.size() * 8 / static_cast<std::uint64_t>(width) : 1ull << 32;
  if (count > fit)
    fail(file, fmt::format("{}: {} values of {} bits, but its bytestream holds {} bytes", what, count, width,
                           bytes.size()));
  std::vector<double> out(count);
  if (f.kind == Field::Kind::Float32 || f.kind == Field::Kind::Float64) {
    for (std::uint64_t i = 0; i < count; ++i)
      out[i] = f.kind == Field::Kind::Float32 ? load_le<float>(reinterpret_cast<const char*>(&bytes[4 * i]))
                                              : load_le<double>(reinterpret_cast<const char*>(&bytes[8 * i]));
    return out;
  }
  // Bit-packed, least significant bit first, values running on across bytes (and across packets).
  bytes.resize(bytes.size() + 16, 0);
  const std::uint64_t mask = f.bits == 64 ? ~0ull : (1ull << f.bits) - 1;
  for (std::uint64_t i = 0, bit = 0; i < count; ++i, bit += static_cast<std::uint64_t>(f.bits)) {
    __uint128_t word;
    std::memcpy(&word, &bytes[bit >> 3], sizeof word);
    const auto raw = static_cast<std::uint64_t>(word >> (bit & 7)) & mask;
    const auto v = static_cast<std::int64_t>(static_cast<std::uint64_t>(f.minimum) + raw);
    if (v > f.maximum) fail(file, fmt::format("{}: value {} of record {} is above the maximum {}", what, v, i, f.maximum));
    out[i] = f.kind == Field::Kind::Scaled ? static_cast<double>(v) * f.scale + f.offset : static_cast<double>(v);
  }
  return out;
}

struct Scan {
  std::vector<Field> fields;
  const XmlNode* color_limits = nullptr;  // inside the parsed XML, which outlives the scans
  std::uint64_t records = 0, offset = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int line = 0;
};

Eigen::Isometry3d pose_of(const XmlNode* pose, const std::string& file) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (!pose) return t;
  auto value = [&](const XmlNode* parent, const char* key, double fallback) {
    const XmlNode* n = parent ? parent->child(key) : nullptr;
    return n ? number(*n, file, std::string("pose ") + key) : fallback;
  };
  if (const XmlNode* r = pose->child("rotation")) {
    Eigen::Quaterniond q(value(r, "w", 1), value(r, "x", 0), value(r, "y", 0), value(r, "z", 0));
    if (!(q.norm() > 1e-9)) fail(file, fmt::format("XML line {}: pose rotation is a zero quaternion", r->line));
    t.linear() = q.normalized().toRotationMatrix();
  }
  const XmlNode* tr = pose->child("translation");
  t.translation() = Eigen::Vector3d(value(tr, "x", 0), value(tr, "y", 0), value(tr, "z", 0));
  return t;
}

std::vector<Scan> scans_of(const XmlNode& root, const std::string& file) {
  const XmlNode* data3d = root.child("data3D");
  if (!data3d) fail(file, "E57 XML has no data3D (no scans)");
  std::vector<Scan> scans;
  for (const auto& child : data3d->children) {
    Scan s;
    s.line = child->line;
    const XmlNode* points = child->child("points");
    const std::string what = fmt::format("data3D {}", scans.size());
    if (!points || !points->attribute("type") || *points->attribute("type") != "CompressedVector")
      fail(file, fmt::format("XML line {}: {} has no CompressedVector 'points'", child->line, what));
    s.records = attribute<std::uint64_t>(*points, "recordCount", 0, file);
    s.offset = attribute<std::uint64_t>(*points, "fileOffset", 0, file);
    if (!points->attribute("recordCount") || !points->attribute("fileOffset"))
      fail(file, fmt::format("XML line {}: {} points lack recordCount or fileOffset", points->line, what));
    const XmlNode* prototype = points->child("prototype");
    if (!prototype) fail(file, fmt::format("XML line {}: {} points have no prototype", points->line, what));
    for (const auto& f : prototype->children) s.fields.push_back(field_of(*f, file));
    s.pose = pose_of(child->child("pose"), file);
    s.color_limits = child->child("colorLimits");
    scans.push_back(std::move(s));
  }
  return scans;
}

// The bytestream of every field of one scan: the CompressedVector's data packets, buffers appended per field.
std::vector<std::vector<unsigned char>> bytestreams(const LogicalFile& f, const Scan& s, const std::string& what) {
  const std::uint64_t start = f.logical(s.offset, what);
  const unsigned char* h = f.span(start, 32, what + " section header");
  if (h[0] != 1) fail(f.name(), fmt::format("{}: section id {} at offset {}, not a CompressedVector", what, h[0], s.offset));
  const auto length = load_le<std::uint64_t>(reinterpret_cast<const char*>(h + 8));
  const auto data = load_le<std::uint64_t>(reinterpret_cast<const char*>(h + 16));
  std::vector<std::vector<unsigned char>> streams(s.fields.size());
  if (s.records == 0) return streams;
  std::uint64_t at = f.logical(data, what + " data"), end = start + length;
  f.span(start, length, what + " section");
  while (at < end) {
    const unsigned char* p = f.span(at, 4, what + " packet");
    const std::uint64_t size = load_le<std::uint16_t>(reinterpret_cast<const char*>(p + 2)) + 1ull;
    if (at + size > end)
      fail(f.name(), fmt::format("{}: a packet at logical offset {} runs past the end of its section", what, at));
    if (p[0] == 1) {
      p = f.span(at, size, what + " data packet");
      const auto count = load_le<std::uint16_t>(reinterpret_cast<const char*>(p + 4));
      if (count != s.fields.size())
        fail(f.name(), fmt::format("{}: a data packet at {} has {} bytestreams for {} fields", what, at, count,
                                   s.fields.size()));
      std::uint64_t next = 6 + 2ull * count;
      for (std::size_t k = 0; k < count; ++k) {
        const auto n = load_le<std::uint16_t>(reinterpret_cast<const char*>(p + 6 + 2 * k));
        if (next + n > size) fail(f.name(), fmt::format("{}: a data packet at {} overruns its length", what, at));
        streams[k].insert(streams[k].end(), p + next, p + next + n);
        next += n;
      }
    } else if (p[0] != 0 && p[0] != 2) {
      fail(f.name(), fmt::format("{}: packet of unknown type {} at logical offset {}", what, p[0], at));
    }
    at += size;
  }
  return streams;
}

int find(const std::vector<Field>& fields, const char* name) {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

CloudReadResult read_e57(const std::filesystem::path& path, const CloudReadOptions& options) {
  const FileBuffer buffer(path);
  const LogicalFile file(buffer);
  const std::string& name = file.name();
  const auto root = parse_xml(file.xml(), name);
  const std::vector<Scan> scans = scans_of(*root, name);
  std::uint64_t total = 0;
  for (const auto& s : scans) total += s.records;
  bool colours = !scans.empty();
  for (const auto& s : scans)
    colours = colours && find(s.fields, "colorRed") >= 0 && find(s.fields, "colorGreen") >= 0 &&
              find(s.fields, "colorBlue") >= 0;
  // A reservation, not a promise: capped by the file's size, so a forged recordCount cannot allocate first.
  CloudBuilder b(name, options, false, colours, std::min<std::uint64_t>(total, buffer.size()));
  std::size_t index = 0;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const Scan& s = scans[k];
    const std::string what = fmt::format("data3D {}", k);
    const bool cartesian = find(s.fields, "cartesianX") >= 0;
    const char* const names[3] = {cartesian ? "cartesianX" : "sphericalRange",
                                  cartesian ? "cartesianY" : "sphericalAzimuth",
                                  cartesian ? "cartesianZ" : "sphericalElevation"};
    int slot[3];
    for (int a = 0; a < 3; ++a)
      if ((slot[a] = find(s.fields, names[a])) < 0)
        fail(name, fmt::format("XML line {}: {} has neither cartesianX/Y/Z nor sphericalRange/Azimuth/Elevation",
                               s.line, what));
    auto streams = bytestreams(file, s, what);
    auto column = [&](int i) {
      return decode(s.fields[i], std::move(streams[i]), s.records, name, what + " " + s.fields[i].name);
    };
    const std::vector<double> c0 = column(slot[0]), c1 = column(slot[1]), c2 = column(slot[2]);
    const int invalid = find(s.fields, cartesian ? "cartesianInvalidState" : "sphericalInvalidState");
    const std::vector<double> state = invalid >= 0 ? column(invalid) : std::vector<double>();
    std::vector<double> rgb[3];
    double lo[3] = {0, 0, 0}, span[3] = {1, 1, 1};
    if (colours)
      for (int c = 0; c < 3; ++c) {
        const char* channel = c == 0 ? "Red" : c == 1 ? "Green" : "Blue";
        const Field& f = s.fields[find(s.fields, (std::string("color") + channel).c_str())];
        rgb[c] = column(find(s.fields, (std::string("color") + channel).c_str()));
        // The scan's colorLimits when it has them, else the field's declared range, else 0-255.
        double low = f.low, high = f.high;
        if (s.color_limits) {
          if (const XmlNode* n = s.color_limits->child(std::string("color") + channel + "Minimum")) low = number(*n, name, "colour limit");
          if (const XmlNode* n = s.color_limits->child(std::string("color") + channel + "Maximum")) high = number(*n, name, "colour limit");
        }
        if (!(high > low)) low = 0, high = 255;
        lo[c] = low;
        span[c] = high - low;
      }
    for (std::uint64_t r = 0; r < s.records; ++r, ++index) {
      if (!state.empty() && state[r] != 0) continue;  // 1: direction only, 2: no return
      Eigen::Vector3d p(c0[r], c1[r], c2[r]);
      if (!cartesian)
        p = Eigen::Vector3d(c0[r] * std::cos(c2[r]) * std::cos(c1[r]), c0[r] * std::cos(c2[r]) * std::sin(c1[r]),
                            c0[r] * std::sin(c2[r]));
      p = s.pose * p;
      if (!b.keep(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()), index, 0)) continue;
      if (colours) {
        std::uint32_t c = 0;
        for (int ch = 0; ch < 3; ++ch)
          c = (c << 8) | static_cast<std::uint32_t>(std::lround(std::clamp((rgb[ch][r] - lo[ch]) / span[ch], 0.0, 1.0) * 255));
        b.color(c);
      }
    }
  }
  return b.finish("e57", "binary");
}

}  // namespace cellmap::io
