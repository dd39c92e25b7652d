// The hologram seed pose exported by the headset (YAML or JSON; matrix or position + orientation).
#include "fuzz_input.hpp"
#include "pose_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("seed.yaml", data, size);
  cellmap::fuzz::refused_or_read([&] { cellmap::robot::read_pose_file(p); });
  return 0;
}
