// 16-bit (and 8-bit) greyscale depth PNGs through libpng, from memory.
#include "fuzz_input.hpp"
#include "image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint16_t> px;
  cellmap::fuzz::refused_or_read([&] { cellmap::mapping::decode_png(data, size, "in.png", px); });
  return 0;
}
