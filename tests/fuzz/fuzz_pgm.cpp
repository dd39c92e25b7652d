// Binary PGM depth frames, decoded from memory as the frame store does, then checked as a StreamRecorder frame.
#include "fuzz_input.hpp"
#include "image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint16_t> px;
  cellmap::fuzz::refused_or_read([&] {
    const auto got = cellmap::mapping::decode_pgm(data, size, "in.pgm", px);
    cellmap::mapping::check_depth_image(got, "in.pgm", {320, 288, 0}, true);
  });
  return 0;
}
