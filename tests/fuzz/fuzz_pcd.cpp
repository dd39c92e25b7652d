// PCD: ascii, binary and binary_compressed (the DATA line decides), with the NaN policy both ways.
#include "formats.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("in.pcd", data, size);
  cellmap::io::CloudReadOptions keep_nan;
  keep_nan.drop_nan = false;
  cellmap::fuzz::refused_or_read([&] { cellmap::io::read_pcd(p); });
  cellmap::fuzz::refused_or_read([&] { cellmap::io::read_pcd(p, keep_nan); });
  return 0;
}
