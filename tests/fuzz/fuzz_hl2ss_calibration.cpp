// hl2ss calibration folder of a 4x3 sensor: uv2xy.bin (96 bytes), scale.bin (4), extrinsics.bin (the rest).
#include <algorithm>

#include "fuzz_input.hpp"
#include "ray_tables.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto dir = cellmap::fuzz::scratch() / "calibration";
  const std::size_t a = std::min<std::size_t>(size, 96), b = std::min<std::size_t>(size - a, 4);
  cellmap::fuzz::write_file(dir / "uv2xy.bin", data, a);
  cellmap::fuzz::write_file(dir / "scale.bin", data + a, b);
  cellmap::fuzz::write_file(dir / "extrinsics.bin", data + a + b, size - a - b);
  cellmap::fuzz::refused_or_read([&] { cellmap::mapping::read_hl2ss_calibration(dir, 4, 3); });
  return 0;
}
