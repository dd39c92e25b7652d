#include "cellmap/kit/tar.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstring>
#include <fstream>

#include "cellmap/error.hpp"

namespace cellmap::kit {

namespace {

constexpr std::size_t kBlock = 512;

std::uint64_t parse_octal(const unsigned char* f, std::size_t len, bool& ok) {
  // GNU base-256: the top bit of the first byte set means a big-endian binary number follows.
  if (f[0] & 0x80) {
    std::uint64_t v = f[0] & 0x7F;
    for (std::size_t i = 1; i < len; ++i) v = (v << 8) | f[i];
    ok = true;
    return v;
  }
  std::uint64_t v = 0;
  std::size_t i = 0;
  while (i < len && (f[i] == ' ' || f[i] == 0)) ++i;
  bool digits = false;
  for (; i < len && f[i] >= '0' && f[i] <= '7'; ++i) {
    v = v * 8 + (f[i] - '0');
    digits = true;
  }
  for (; i < len; ++i)
    if (f[i] != ' ' && f[i] != 0) { ok = false; return 0; }
  ok = digits;
  return v;
}

std::string field(const unsigned char* f, std::size_t len) {
  std::size_t n = 0;
  while (n < len && f[n]) ++n;
  return std::string(reinterpret_cast<const char*>(f), n);
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::vector<TarMember> index_tar(const std::filesystem::path& archive) {
  const std::string what = archive.filename().string();
  std::ifstream in(archive, std::ios::binary | std::ios::ate);
  if (!in) throw Error(what + ": cannot open");
  const std::uint64_t total = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  std::vector<TarMember> members;
  std::uint64_t pos = 0;
  std::string long_name;  // from a GNU 'L' entry, for the next member
  unsigned char h[kBlock];
  int index = 0;
  while (true) {
    if (pos + kBlock > total) {
      if (pos == total && !members.empty()) break;  // some writers omit the two zero blocks
      throw Error(fmt::format("{}: truncated: archive ends inside the header of member {}", what, index));
    }
    in.seekg(static_cast<std::streamoff>(pos));
    in.read(reinterpret_cast<char*>(h), kBlock);
    if (!in) throw Error(fmt::format("{}: read failed at byte {}", what, pos));
    bool zero = true;
    for (auto c : h) if (c) { zero = false; break; }
    if (zero) break;
    std::string name = field(h, 100);
    bool ok = false;
    const std::uint64_t stored_sum = parse_octal(h + 148, 8, ok);
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < kBlock; ++i) sum += (i >= 148 && i < 156) ? ' ' : h[i];
    if (!ok || stored_sum != sum)
      throw Error(fmt::format("{}: member {} ('{}'): header checksum mismatch (not a tar archive, or corrupt)", what,
                              index, name));
    const std::uint64_t size = parse_octal(h + 124, 12, ok);
    if (!ok) throw Error(fmt::format("{}: member {} ('{}'): bad size field", what, index, name));
    if (std::memcmp(h + 257, "ustar", 5) == 0) {
      const std::string prefix = field(h + 345, 155);
      if (!prefix.empty()) name = prefix + "/" + name;
    }
    const char type = static_cast<char>(h[156]);
    const std::uint64_t data = pos + kBlock;
    if (data + size > total)
      throw Error(fmt::format("{}: member {} ('{}'): truncated: {} of {} bytes present", what, index, name,
                              total > data ? total - data : 0, size));
    if (type == 'L') {
      std::string ln(size, '\0');
      in.seekg(static_cast<std::streamoff>(data));
      in.read(ln.data(), static_cast<std::streamsize>(size));
      long_name = field(reinterpret_cast<const unsigned char*>(ln.data()), ln.size());
    } else {
      if (type == '0' || type == '\0' || type == '7') {
        if (!long_name.empty()) name = long_name;
        members.push_back({base_name(name), data, size});
      }
      long_name.clear();
    }
    pos = data + (size + kBlock - 1) / kBlock * kBlock;
    ++index;
  }
  return members;
}

std::vector<unsigned char> read_tar_member(const std::filesystem::path& archive, const TarMember& m) {
  std::ifstream in(archive, std::ios::binary);
  std::vector<unsigned char> bytes(m.size);
  if (in) {
    in.seekg(static_cast<std::streamoff>(m.offset));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(m.size));
  }
  if (!in) throw Error(fmt::format("{}: member '{}': read failed", archive.filename().string(), m.name));
  return bytes;
}

TarWriter::TarWriter(const std::filesystem::path& file) : path_(file) {
  f_ = std::fopen(file.c_str(), "wb");
  if (!f_) throw Error(file.string() + ": cannot write");
}

void TarWriter::add(const std::string& name, const void* data, std::size_t size) {
  if (name.size() >= 100) throw Error(path_.string() + ": member name too long: " + name);
  char h[kBlock] = {};
  std::memcpy(h, name.data(), name.size());
  std::snprintf(h + 100, 8, "%07o", 0644);
  std::snprintf(h + 108, 8, "%07o", 0);
  std::snprintf(h + 116, 8, "%07o", 0);
  std::snprintf(h + 124, 12, "%011llo", static_cast<unsigned long long>(size));
  std::snprintf(h + 136, 12, "%011o", 0);
  h[156] = '0';
  std::memcpy(h + 257, "ustar", 6);
  std::memcpy(h + 263, "00", 2);
  std::memset(h + 148, ' ', 8);
  unsigned sum = 0;
  for (unsigned char c : h) sum += c;
  std::snprintf(h + 148, 8, "%06o", sum);
  h[155] = ' ';
  std::fwrite(h, 1, kBlock, f_);
  std::fwrite(data, 1, size, f_);
  static const char zeros[kBlock] = {};
  if (size % kBlock) std::fwrite(zeros, 1, kBlock - size % kBlock, f_);
}

void TarWriter::close() {
  if (!f_) return;
  static const char zeros[2 * kBlock] = {};
  std::fwrite(zeros, 1, sizeof zeros, f_);
  const bool bad = std::ferror(f_) != 0;
  std::fclose(f_);
  f_ = nullptr;
  if (bad) throw Error(path_.string() + ": write failed");
}

TarWriter::~TarWriter() {
  if (f_) std::fclose(f_);
}

void write_tar(const std::filesystem::path& archive,
               const std::vector<std::pair<std::string, std::vector<unsigned char>>>& files) {
  TarWriter w(archive);
  for (const auto& [name, bytes] : files) w.add(name, bytes.data(), bytes.size());
  w.close();
}

}  // namespace cellmap::kit
