#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>

#include "cellmap/types/depth.hpp"

namespace cellmap::mapping {

// Depth frames recorded with hl2ss, with the device's calibration folder (uv2xy.bin, scale.bin, extrinsics.bin).
// `frames` holds `<timestamp>.png` or `<timestamp>.pgm` 16-bit depth images (and optionally
// `<timestamp>_ab.png|pgm`); `poses` has one line per pose: timestamp and the 16 values of the 4x4 rig-to-world
// matrix row by row (the layout of StreamRecorder's rig2world.txt). camera_to_world = rig2world * inverse(rig2cam).
struct Hl2ssOptions {
  std::filesystem::path calibration;
  std::filesystem::path frames;
  std::filesystem::path poses;
  int width = 320;
  int height = 288;
  std::int64_t pose_tolerance = 0;
};

std::shared_ptr<DepthSequence> read_hl2ss(const Hl2ssOptions& options);

}  // namespace cellmap::mapping
