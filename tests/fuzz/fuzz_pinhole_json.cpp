// Open3D PinholeCameraIntrinsic JSON (camera_primesense.json).
#include "depth_folder_reader.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = cellmap::fuzz::write_input("camera.json", data, size);
  cellmap::fuzz::refused_or_read([&] { cellmap::mapping::read_open3d_intrinsics(p); });
  return 0;
}
