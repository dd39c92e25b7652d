// 16-bit (and 8-bit) greyscale depth PNGs through libpng, as a frame reader decodes them: from memory without an
// expected size (the first frame of a depth folder), then against a 320x288 ray table, then the header alone from
// a file (png_size, which sizes a depth folder's rays). A header bigger than the bytes can hold must be refused
// before its pixels are allocated: .ci/fuzz's -malloc_limit_mb makes such an allocation a finding. A mutation
// almost always breaks a chunk's CRC, which libpng checks first (24 M inputs of the earlier target never reached
// the 20 GB allocation a forged IHDR asked for), so each input is decoded as it is and once more with every
// chunk's CRC made right.
#include <zlib.h>

#include "fuzz_input.hpp"
#include "image_io.hpp"

namespace {

void decode_all_ways(const std::uint8_t* data, std::size_t size) {
  using namespace cellmap::mapping;
  std::vector<std::uint16_t> px;
  cellmap::fuzz::refused_or_read([&] { decode_png(data, size, "in.png", px); });
  cellmap::fuzz::refused_or_read([&] {
    const ImageSize table{320, 288};
    const auto got = decode_png(data, size, "in.png", px, cellmap::kit::PngPixels::grey, table);
    check_depth_image(got, "in.png", table, true);
  });
  const auto p = cellmap::fuzz::write_input("in.png", data, size);
  cellmap::fuzz::refused_or_read([&] { png_size(p, "in.png"); });
}

// Every chunk after the signature: 4-byte length, 4-byte type, data, CRC-32 of type and data.
bool fix_crcs(std::vector<std::uint8_t>& b) {
  bool changed = false;
  for (std::size_t at = 8; at + 12 <= b.size();) {
    const std::size_t len = (std::size_t(b[at]) << 24) | (b[at + 1] << 16) | (b[at + 2] << 8) | b[at + 3];
    if (len > b.size() - at - 12) break;
    const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0, b.data() + at + 4, static_cast<uInt>(len + 4)));
    for (int k = 0; k < 4; ++k) {
      const auto v = static_cast<std::uint8_t>(crc >> (24 - 8 * k));
      changed |= b[at + 8 + len + k] != v;
      b[at + 8 + len + k] = v;
    }
    at += len + 12;
  }
  return changed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  decode_all_ways(data, size);
  std::vector<std::uint8_t> fixed(data, data + size);
  if (fix_crcs(fixed)) decode_all_ways(fixed.data(), fixed.size());
  return 0;
}
