// Binary PGM depth frames as the frame store decodes them: from memory without an expected size, then against a
// StreamRecorder's 320x288 long-throw size with the 16-bit check, then the header alone from a file (pgm_size).
#include "fuzz_input.hpp"
#include "image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cellmap::mapping;
  std::vector<std::uint16_t> px;
  cellmap::fuzz::refused_or_read([&] { decode_pgm(data, size, "in.pgm", px); });
  cellmap::fuzz::refused_or_read([&] {
    check_depth_image(decode_pgm(data, size, "in.pgm", px, {320, 288}), "in.pgm", {320, 288}, true);
  });
  const auto p = cellmap::fuzz::write_input("in.pgm", data, size);
  cellmap::fuzz::refused_or_read([&] { pgm_size(p, "in.pgm"); });
  return 0;
}
