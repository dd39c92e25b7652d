// Voxel edit files (YAML or JSON) as the headset sends them back.
#include "edits.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("edits.yaml", data, size);
  cellmap::fuzz::refused_or_read([&] { cellmap::occupancy::read_edits(p.string()); });
  return 0;
}
