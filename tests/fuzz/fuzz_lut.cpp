// StreamRecorder `*_lut.bin`: the first byte picks the width (1-16), the rest is the table.
#include "fuzz_input.hpp"
#include "ray_tables.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int width = 1 + data[0] % 16;
  const int height = std::max<int>(1, static_cast<int>((size - 1) / (12u * width)));
  const auto p = cellmap::fuzz::write_input("Depth Long Throw_lut.bin", data + 1, size - 1);
  cellmap::fuzz::refused_or_read([&] { cellmap::kit::read_stream_recorder_lut(p, "lut", width, height); });
  return 0;
}
