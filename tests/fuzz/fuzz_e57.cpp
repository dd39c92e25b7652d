// ASTM E57: pages with CRCs, the XML section, binary sections of every scan. A mutation almost always breaks a
// page's CRC-32C, which would keep the fuzzer at the first check: each input is read as it is and once more with
// the header's file length and every page's CRC made right, so the XML and binary parsers are reached.
#include <cstring>
#include <vector>

#include "formats.hpp"
#include "fuzz_input.hpp"

namespace {
bool fix_up(std::vector<unsigned char>& b) {
  if (b.size() < 48) return false;
  std::uint64_t page = 0;
  std::memcpy(&page, b.data() + 40, 8);
  if (page < 64 || page > (1u << 20) || (page & (page - 1)) != 0 || b.size() % page != 0) return false;
  const std::uint64_t length = b.size();
  std::memcpy(b.data() + 16, &length, 8);
  for (std::size_t at = 0; at < b.size(); at += page) {
    const std::uint32_t crc = cellmap::io::crc32c(b.data() + at, page - 4);
    for (int k = 0; k < 4; ++k) b[at + page - 4 + k] = static_cast<unsigned char>(crc >> (24 - 8 * k));
  }
  return true;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("in.e57", data, size);
  cellmap::fuzz::refused_or_read([&] { cellmap::io::read_e57(p); });
  std::vector<unsigned char> fixed(data, data + size);
  if (fix_up(fixed)) {
    const auto q = cellmap::fuzz::write_input("fixed.e57", fixed.data(), fixed.size());
    cellmap::fuzz::refused_or_read([&] { cellmap::io::read_e57(q); });
  }
  return 0;
}
