// OBJ, read as a mesh and as a cloud (its vertices).
#include "formats.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("in.obj", data, size);
  cellmap::fuzz::refused_or_read([&] { cellmap::io::read_obj(p); });
  cellmap::fuzz::refused_or_read([&] { cellmap::io::read_cloud_file(p, "obj"); });
  return 0;
}
