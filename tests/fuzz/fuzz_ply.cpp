// PLY (ascii, binary little and big endian), read as a cloud and as a mesh.
#include "formats.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("in.ply", data, size);
  cellmap::fuzz::refused_or_read([&] { cellmap::io::read_ply_cloud(p); });
  cellmap::fuzz::refused_or_read([&] { cellmap::io::read_ply_mesh(p); });
  return 0;
}
