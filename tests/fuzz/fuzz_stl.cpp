// STL, binary or ascii (told apart by size).
#include "formats.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("in.stl", data, size);
  cellmap::fuzz::refused_or_read([&] { cellmap::io::read_stl(p); });
  return 0;
}
