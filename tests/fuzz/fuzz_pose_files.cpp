// The text pose files, each reader on the same bytes: StreamRecorder `*_extrinsics.txt` (one 4x4) and
// `*_rig2world.txt` (timestamped 4x4s), the Redwood `.log`, TUM `groundtruth.txt`.
#include "fuzz_input.hpp"
#include "pose_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cellmap::mapping;
  const auto p = cellmap::fuzz::write_input("poses.txt", data, size);
  cellmap::fuzz::refused_or_read([&] { read_matrix_file(p, "extrinsics"); });
  cellmap::fuzz::refused_or_read([&] { read_timed_matrices(p, "rig2world"); });
  cellmap::fuzz::refused_or_read([&] { read_redwood_log(p, "log"); });
  cellmap::fuzz::refused_or_read([&] { read_tum_trajectory(p, "groundtruth"); });
  return 0;
}
