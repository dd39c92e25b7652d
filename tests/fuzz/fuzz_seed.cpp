// A pose file (robot.seed, eval.referencing): YAML or JSON; matrix or position + orientation.
#include "fuzz_input.hpp"
#include "cellmap/kit/pose_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("seed.yaml", data, size);
  cellmap::fuzz::refused_or_read([&] { cellmap::kit::read_pose_file(p); });
  return 0;
}
