// Safety zone files (YAML or JSON).
#include "fuzz_input.hpp"
#include "zone_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("zones.yaml", data, size);
  cellmap::fuzz::refused_or_read([&] { cellmap::zones::read_zones(p.string()); });
  return 0;
}
