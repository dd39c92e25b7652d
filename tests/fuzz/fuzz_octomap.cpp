// OctoMap .bt and .ot: the same bytes read both ways.
#include "fuzz_input.hpp"
#include "octomap_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("in.bt", data, size);
  cellmap::fuzz::refused_or_read([&] { cellmap::io::read_octomap(p, "bt"); });
  cellmap::fuzz::refused_or_read([&] { cellmap::io::read_octomap(p, "ot"); });
  return 0;
}
